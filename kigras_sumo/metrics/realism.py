"""Sim-Agents-style realism likelihoods: how likely is the log under the simulated futures?

For each agent, the R × T simulated values of a feature make a histogram (values clipped
into range, pseudocount 0.1 per bin, normalised); the logged value's bin probability is
its likelihood; a feature's score is exp(mean log-likelihood) over the valid (agent, step)
pairs. Event features (collision, offroad) are Bernoulli per agent: the fraction of
rollouts with the event (pseudocount 0.001) scores whether the log had it.

This module holds the likelihood machinery, the four kinematic features and the distance
to the nearest object (collision); time to collision is in :mod:`.features`, the map
features in :mod:`.map_features`, the meta-metric in :mod:`.sim_agents`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kigras_sumo.metrics.features import (
    MetricResult,
    angular_acceleration,
    angular_speed,
    linear_acceleration,
    linear_speed,
    rounded_box_distance,
)


@dataclass(frozen=True)
class HistogramSpec:
    """Range and bins of a feature's histogram, and its meta-metric weight."""

    lo: float
    hi: float
    bins: int
    weight: float


SPECS = {
    "linear_speed": HistogramSpec(0.0, 25.0, 10, 0.05),
    "linear_acceleration": HistogramSpec(-12.0, 12.0, 11, 0.05),
    "angular_speed": HistogramSpec(-0.628, 0.628, 11, 0.05),
    "angular_acceleration": HistogramSpec(-3.14, 3.14, 11, 0.05),
    "distance_to_nearest_object": HistogramSpec(-5.0, 40.0, 10, 0.10),
}
COLLISION_WEIGHT = 0.25


def histogram_log_likelihood(sim: MetricResult, log: MetricResult, spec: HistogramSpec,
                             pseudocount: float = 0.1) -> MetricResult:
    """Log-likelihood (A, T) of the logged values (A, T) under each agent's histogram of
    its simulated values (R, A, T); valid where the log is valid and the agent has
    simulated samples."""
    r, a, t = sim.value.shape
    edges = np.linspace(spec.lo, spec.hi, spec.bins + 1)
    to_bin = lambda v: np.clip(np.searchsorted(edges, np.clip(v, spec.lo, spec.hi),  # noqa: E731
                                               side="right") - 1, 0, spec.bins - 1)
    agent = np.broadcast_to(np.arange(a)[None, :, None], (r, a, t))
    counts = np.bincount((agent * spec.bins + to_bin(np.nan_to_num(sim.value)))[sim.valid],
                         minlength=a * spec.bins).reshape(a, spec.bins).astype(float)
    has = counts.sum(1) > 0
    p = (counts + pseudocount) / (counts + pseudocount).sum(1, keepdims=True)
    ll = np.log(p[np.arange(a)[:, None], to_bin(np.nan_to_num(log.value))])
    valid = log.valid & has[:, None]
    return MetricResult(np.where(valid, ll, np.nan), valid)


def bernoulli_log_likelihood(sim_event: np.ndarray, log_event: np.ndarray,
                             pseudocount: float = 0.001) -> np.ndarray:
    """Log-likelihood (A,) of each agent's logged event (A,) bool given the simulated
    events (R, A) bool."""
    p = (sim_event.sum(0) + pseudocount) / (sim_event.shape[0] + 2 * pseudocount)
    return np.where(log_event, np.log(p), np.log1p(-p))


def score(ll: MetricResult) -> float:
    """exp(mean log-likelihood over valid entries); NaN when nothing is valid."""
    return float(np.exp(ll.value[ll.valid].mean())) if ll.valid.any() else float("nan")


def nearest_object_distance(xy: np.ndarray, yaw: np.ndarray, length: np.ndarray,
                            width: np.ndarray, valid: np.ndarray, rows: np.ndarray | None = None,
                            candidates: int = 4) -> MetricResult:
    """Signed rounded-box distance (..., D, T) from agents ``rows`` (D,) (default: all) to
    their nearest other valid agent; xy (..., A, T, 2), yaw / valid (..., A, T), length /
    width (A,).

    Exact, and cheap: the ``candidates`` others with the smallest lower bound (centre
    distance minus both half-diagonals) are measured; an agent-step where one left out
    could still be nearer (its bound below the best found) is measured against all."""
    lead, (a, t) = xy.shape[:-3], xy.shape[-3:-1]
    rows = np.arange(a) if rows is None else np.asarray(rows, dtype=np.int64)
    xy, yaw, valid = xy.reshape(-1, a, t, 2), yaw.reshape(-1, a, t), valid.reshape(-1, a, t)
    centre = np.linalg.norm(xy[:, None, rows] - xy[:, :, None], axis=-1)  # (B, A, D, T)
    ok = valid[:, :, None] & valid[:, None, rows]
    ok[:, rows, np.arange(len(rows))] = False  # not oneself
    centre = np.moveaxis(np.where(ok, centre, np.inf), 1, -1)  # (B, D, T, A)
    best = np.full(centre.shape[:-1], np.inf)
    if a > 1:
        k = min(candidates, a - 1)
        half = 0.5 * np.hypot(length, width)
        bound = centre - half  # (B, D, T, A): minus my half-diagonal, a lower bound
        cand = np.argpartition(bound, k - 1, axis=-1)[..., :k]  # (B, D, T, k)
        near = np.take_along_axis(centre, cand, -1)
        best = _box_min(xy, yaw, length, width, rows, cand, near)
        kth = np.take_along_axis(bound, cand, -1).max(-1)
        redo = np.nonzero(kth - half[rows][:, None] < best)  # another could be nearer
        if k < a - 1 and len(redo[0]):
            every = np.broadcast_to(np.arange(a), centre.shape)
            best[redo] = _box_min(xy, yaw, length, width, rows, every, centre, redo)
    found = valid[:, rows] & np.isfinite(best)
    shape = (*lead, len(rows), t)
    return MetricResult(np.where(found, best, np.nan).reshape(shape), found.reshape(shape))


def _box_min(xy, yaw, length, width, rows, other, centre, at=None) -> np.ndarray:
    """Min over the agents ``other`` (B, D, T, k) (those at a finite ``centre``) of the
    rounded-box distance from agent rows[d] at step t: (B, D, T), or (n,) at entries ``at``
    (a tuple of index arrays into (B, D, T))."""
    b, d, t = np.indices(other.shape[:-1])
    if at is not None:
        b, d, t, other, centre = b[at], d[at], t[at], other[at], centre[at]
    me = rows[d]
    dist = rounded_box_distance(xy[b, me, t][..., None, :], yaw[b, me, t][..., None],
                                length[me][..., None], width[me][..., None],
                                xy[b[..., None], other, t[..., None]],
                                yaw[b[..., None], other, t[..., None]],
                                length[other], width[other])
    return np.where(np.isfinite(centre), dist, np.inf).min(-1)


def kinematic_features(xy: np.ndarray, yaw: np.ndarray, valid: np.ndarray, dt: float
                       ) -> dict[str, MetricResult]:
    """The four kinematic features of trajectories xy (..., T, 2), yaw / valid (..., T)."""
    return {"linear_speed": linear_speed(xy, valid, dt),
            "linear_acceleration": linear_acceleration(xy, valid, dt),
            "angular_speed": angular_speed(yaw, valid, dt),
            "angular_acceleration": angular_acceleration(yaw, valid, dt)}
