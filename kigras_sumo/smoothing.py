"""Zero-phase smoothing of logged tracks before the inverse kinematics.

NGSIM positions come from video tracking and are noisy at the decimetre level; the
inverse kinematics fits them to 5 cm, so without smoothing the noise becomes the labels:
on raw US-101 consecutive 0.5 s actions differ by 1.77 m/s² on average (SUMO's own
recordings: 0.45), and the model learns to predict noise. See the README, "Data: smoothing".

The smoother is a Gaussian kernel of standard deviation ``sigma_s`` applied as a
normalised convolution over each contiguous run of valid steps: invalid steps get no
weight, runs are never smoothed across gaps, and the ends of a run use the samples they
have (no padding, no phase shift). Headings are unwrapped first; speeds are smoothed where
logged.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from kigras_sumo.constants import LOG_SMOOTHING_S
from kigras_sumo.geometry import wrap_angle
from kigras_sumo.types import AgentTracks, Scene


@dataclass(frozen=True)
class SmoothConfig:
    """Smoothing of logged (real-world) sources before labelling; recorded simulator
    scenes (``.npz``) are exact and never smoothed. ``sigma_s`` = 0 turns it off."""

    sigma_s: float = LOG_SMOOTHING_S

    def __post_init__(self) -> None:
        if not self.sigma_s >= 0:
            raise ValueError(f"SmoothConfig: sigma_s must be ≥ 0 s, got {self.sigma_s}")

    def applies_to(self, path: Path) -> bool:
        return self.sigma_s > 0 and Path(path).suffix != ".npz"


def gaussian_kernel(sigma_steps: float) -> np.ndarray:
    """Normalised Gaussian weights (2·⌈3σ⌉ + 1,) for σ in steps (σ = 0 → [1])."""
    half = int(np.ceil(3 * sigma_steps))
    if half == 0:
        return np.ones(1)
    x = np.arange(-half, half + 1)
    w = np.exp(-0.5 * (x / sigma_steps) ** 2)
    return w / w.sum()


def _runs(valid: np.ndarray) -> np.ndarray:
    """Run label (A, T) int: steps of one contiguous valid run share a label ≥ 1, invalid 0."""
    a, t = valid.shape
    starts = valid & ~np.concatenate([np.zeros((a, 1), bool), valid[:, :-1]], axis=1)
    label = np.cumsum(starts.ravel()).reshape(a, t)
    return np.where(valid, label, 0)


def smooth_series(x: np.ndarray, valid: np.ndarray, kernel: np.ndarray) -> np.ndarray:
    """Gaussian-weighted local linear fit of x (A, T) along T within the valid runs of
    ``valid`` (A, T), evaluated at each step.

    Inside a run this is the plain Gaussian average; near a run's ends the local line
    removes the lag a one-sided average would have (a car at 15 m/s would otherwise be
    put metres behind its logged start). Entries where x is NaN get no weight; entries
    outside ``valid`` are returned unchanged. Returns (A, T) float64.
    """
    half = len(kernel) // 2
    run = _runs(valid)
    have = valid & np.isfinite(x)
    xv = np.where(have, x, 0.0)
    s0, s1, s2, t0, t1 = (np.zeros_like(xv) for _ in range(5))
    t = x.shape[1]
    for k, w in zip(range(-half, half + 1), kernel, strict=True):
        lo, hi = max(0, -k), min(t, t - k)  # target steps whose neighbour t + k exists
        if hi <= lo:
            continue
        m = (run[:, lo:hi] == run[:, lo + k:hi + k]) & have[:, lo + k:hi + k]
        wm = np.where(m, w, 0.0)
        xn = xv[:, lo + k:hi + k]
        s0[:, lo:hi] += wm
        s1[:, lo:hi] += wm * k
        s2[:, lo:hi] += wm * k * k
        t0[:, lo:hi] += wm * xn
        t1[:, lo:hi] += wm * k * xn
    det = s0 * s2 - s1 * s1
    line = det > 1e-9 * np.maximum(s0 * s2, 1e-300)  # ≥ 2 distinct neighbours
    mean = np.where(s0 > 0, t0 / np.where(s0 > 0, s0, 1.0), np.nan)
    fit = np.where(line, (s2 * t0 - s1 * t1) / np.where(line, det, 1.0), mean)
    return np.where(valid & (s0 > 0), fit, x)


def smooth_tracks(tracks: AgentTracks, sigma_s: float) -> AgentTracks:
    """Tracks with xy, yaw and speed smoothed by a Gaussian of σ = ``sigma_s`` seconds
    (0 returns the tracks unchanged). Validity, sizes and ids are kept."""
    if not sigma_s >= 0:
        raise ValueError(f"smoothing sigma must be ≥ 0 s, got {sigma_s}")
    if sigma_s == 0 or tracks.valid.shape[1] < 2:
        return tracks
    kernel = gaussian_kernel(sigma_s / tracks.dt)
    valid = tracks.valid
    xy = np.stack([smooth_series(tracks.xy[..., i], valid, kernel) for i in range(2)], -1)
    yaw_un = _unwrap_runs(tracks.yaw, valid)
    yaw = np.where(valid, wrap_angle(smooth_series(yaw_un, valid, kernel)), tracks.yaw)
    speed = smooth_series(tracks.speed, valid, kernel)
    speed = np.where(np.isfinite(speed), np.maximum(speed, 0.0), speed)
    return replace(tracks, xy=xy, yaw=yaw, speed=speed)


def smooth_scene(scene: Scene, sigma_s: float) -> tuple[Scene, float]:
    """The scene with its agents smoothed, and the mean shift of the valid positions (m)."""
    tracks = smooth_tracks(scene.agents, sigma_s)
    v = scene.agents.valid
    shift = np.linalg.norm(tracks.xy[v] - scene.agents.xy[v], axis=-1)
    return replace(scene, agents=tracks), float(shift.mean()) if shift.size else 0.0


def _unwrap_runs(yaw: np.ndarray, valid: np.ndarray) -> np.ndarray:
    """Headings (A, T) made continuous along each valid run (NaN outside the runs)."""
    d = wrap_angle(np.diff(np.where(valid, yaw, 0.0), axis=1))
    both = valid[:, 1:] & valid[:, :-1]
    step = np.where(both, d, 0.0)
    run = _runs(valid)
    start = valid & np.concatenate([np.ones((valid.shape[0], 1), bool), ~valid[:, :-1]], 1)
    # cumulative turn since each run's first step: total cumsum minus its value at the start
    cum = np.concatenate([np.zeros((valid.shape[0], 1)), np.cumsum(step, axis=1)], axis=1)
    base = np.where(start, np.where(valid, yaw, 0.0) - cum, 0.0)
    first_of_run = np.zeros(run.max(initial=0) + 1)
    first_of_run[run[start]] = base[start]
    out = cum + first_of_run[run]
    return np.where(valid, out, np.nan)
