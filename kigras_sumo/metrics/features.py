"""Per-step features of trajectories, as in the Waymo Sim Agents metrics.

Every function takes arrays with leading batch dimensions and time last, ``(..., T)``, and
returns a :class:`MetricResult`: the feature ``(..., T)`` and its validity mask — a value
needs every step it is computed from to be valid. Central differences:
``d(x)[t] = (x[t+1] − x[t−1]) / 2``, invalid at both ends.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kigras_sumo.geometry import wrap_angle


@dataclass(frozen=True)
class MetricResult:
    """value (..., T) float64 and valid (..., T) bool; value is NaN where not valid."""

    value: np.ndarray
    valid: np.ndarray


def _central(x: np.ndarray, valid: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    d = np.full(x.shape, np.nan)
    d[..., 1:-1] = 0.5 * (x[..., 2:] - x[..., :-2])
    ok = np.zeros(valid.shape, bool)
    ok[..., 1:-1] = valid[..., 2:] & valid[..., :-2]
    return d, ok


def _result(value: np.ndarray, valid: np.ndarray) -> MetricResult:
    valid = valid & np.isfinite(value)
    return MetricResult(np.where(valid, value, np.nan), valid)


def linear_speed(xy: np.ndarray, valid: np.ndarray, dt: float) -> MetricResult:
    """‖central difference of xy (..., T, 2)‖ / dt (m/s)."""
    dx, ok = _central(xy[..., 0], valid)
    dy, _ = _central(xy[..., 1], valid)
    return _result(np.hypot(dx, dy) / dt, ok)


def linear_acceleration(xy: np.ndarray, valid: np.ndarray, dt: float) -> MetricResult:
    """Central difference of the linear speed / dt (m/s²)."""
    v = linear_speed(xy, valid, dt)
    a, ok = _central(v.value, v.valid)
    return _result(a / dt, ok)


def angular_speed(yaw: np.ndarray, valid: np.ndarray, dt: float) -> MetricResult:
    """Wrapped central difference of the heading / dt (rad/s)."""
    d = np.full(yaw.shape, np.nan)
    d[..., 1:-1] = 0.5 * wrap_angle(yaw[..., 2:] - yaw[..., :-2])
    ok = np.zeros(valid.shape, bool)
    ok[..., 1:-1] = valid[..., 2:] & valid[..., :-2]
    return _result(d / dt, ok)


def angular_acceleration(yaw: np.ndarray, valid: np.ndarray, dt: float) -> MetricResult:
    """Central difference of the angular speed / dt (rad/s²)."""
    w = angular_speed(yaw, valid, dt)
    a, ok = _central(w.value, w.valid)
    return _result(a / dt, ok)


def _segment_point_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance (...) from points p (..., 2) to segments a–b (..., 2)."""
    ab = b - a
    t = np.clip(((p - a) * ab).sum(-1) / np.maximum((ab * ab).sum(-1), 1e-12), 0.0, 1.0)
    return np.linalg.norm(a + t[..., None] * ab - p, axis=-1)


def box_distance(c1: np.ndarray, c2: np.ndarray) -> np.ndarray:
    """Signed distance (...) between convex quadrilaterals c1, c2 (..., 4, 2) (m).

    Apart: the exact distance (the smallest vertex-to-edge distance either way). Overlapping:
    minus the penetration depth (the smallest overlap over the 4 separating axes).
    """
    c1, c2 = np.broadcast_arrays(c1, c2)
    e1 = np.stack([c1, np.roll(c1, -1, axis=-2)], axis=-2)  # (..., 4 edges, 2 ends, 2)
    e2 = np.stack([c2, np.roll(c2, -1, axis=-2)], axis=-2)
    d12 = _segment_point_distance(c1[..., :, None, :], e2[..., None, :, 0, :],
                                  e2[..., None, :, 1, :]).min(axis=(-1, -2))
    d21 = _segment_point_distance(c2[..., :, None, :], e1[..., None, :, 0, :],
                                  e1[..., None, :, 1, :]).min(axis=(-1, -2))
    apart = np.minimum(d12, d21)
    axes = np.concatenate([e1[..., :2, 1, :] - e1[..., :2, 0, :],
                           e2[..., :2, 1, :] - e2[..., :2, 0, :]], axis=-2)  # (..., 4, 2)
    axes = axes / np.maximum(np.linalg.norm(axes, axis=-1, keepdims=True), 1e-12)
    p1 = (c1[..., None, :, :] * axes[..., :, None, :]).sum(-1)  # (..., 4 axes, 4 corners)
    p2 = (c2[..., None, :, :] * axes[..., :, None, :]).sum(-1)
    gap = np.maximum(p1.min(-1) - p2.max(-1), p2.min(-1) - p1.max(-1))  # (..., 4)
    separation = gap.max(-1)
    return np.where(separation > 0, apart, separation)


def rect_distance(xy1, yaw1, hl1, hw1, xy2, yaw2, hl2, hw2) -> np.ndarray:
    """Signed distance (...) between rectangles given by centre (..., 2), yaw and half
    length / width (...) (m) — what :func:`box_distance` gives for their corners, in closed
    form: apart, the smallest corner-to-rectangle distance either way (exact for convex
    polygons); overlapping, minus the smallest overlap over the 4 separating axes."""
    dx, dy = xy2[..., 0] - xy1[..., 0], xy2[..., 1] - xy1[..., 1]
    c1, s1, c2, s2 = np.cos(yaw1), np.sin(yaw1), np.cos(yaw2), np.sin(yaw2)
    cd, sd = np.abs(c1 * c2 + s1 * s2), np.abs(s2 * c1 - c2 * s1)  # |cos|, |sin| of Δyaw
    gaps = (np.abs(c1 * dx + s1 * dy) - hl1 - hl2 * cd - hw2 * sd,  # axes of box 1
            np.abs(c1 * dy - s1 * dx) - hw1 - hl2 * sd - hw2 * cd,
            np.abs(c2 * dx + s2 * dy) - hl2 - hl1 * cd - hw1 * sd,  # axes of box 2
            np.abs(c2 * dy - s2 * dx) - hw2 - hl1 * sd - hw1 * cd)
    separation = np.maximum(np.maximum(gaps[0], gaps[1]), np.maximum(gaps[2], gaps[3]))
    apart = np.minimum(_corners_to_rect(dx, dy, c1, s1, hl1, hw1, c2, s2, hl2, hw2),
                       _corners_to_rect(-dx, -dy, c2, s2, hl2, hw2, c1, s1, hl1, hw1))
    return np.where(separation > 0, apart, separation)


def _corners_to_rect(dx, dy, c1, s1, hl1, hw1, c2, s2, hl2, hw2) -> np.ndarray:
    """Smallest distance from a corner of rectangle 1 (centre at −(dx, dy) from rectangle
    2's centre) to rectangle 2."""
    best = None
    for a, b in ((1, 1), (1, -1), (-1, 1), (-1, -1)):
        px = a * hl1 * c1 - b * hw1 * s1 - dx  # the corner relative to rectangle 2's centre
        py = a * hl1 * s1 + b * hw1 * c1 - dy
        lx = np.maximum(np.abs(c2 * px + s2 * py) - hl2, 0.0)
        ly = np.maximum(np.abs(c2 * py - s2 * px) - hw2, 0.0)
        d = np.hypot(lx, ly)
        best = d if best is None else np.minimum(best, d)
    return best


def rounded_box_distance(xy1, yaw1, length1, width1, xy2, yaw2, length2, width2) -> np.ndarray:
    """Signed distance (...) between boxes with rounded corners (the Sim Agents rule):
    each box is shrunk by r = 0.7·min(L, W)/2 per side, then distance of the cores − r1 − r2."""
    r1 = 0.35 * np.minimum(length1, width1)
    r2 = 0.35 * np.minimum(length2, width2)
    return rect_distance(xy1, yaw1, 0.5 * length1 - r1, 0.5 * width1 - r1,
                         xy2, yaw2, 0.5 * length2 - r2, 0.5 * width2 - r2) - r1 - r2


TTC_CAP_S = 5.0
TTC_MAX_HEADING = np.deg2rad(75.0)


def time_to_collision(xy: np.ndarray, yaw: np.ndarray, speed: np.ndarray, length: np.ndarray,
                      width: np.ndarray, valid: np.ndarray, rows: np.ndarray | None = None
                      ) -> MetricResult:
    """Time to collision (..., D, T) of agents ``rows`` (default: all) with the nearest box
    ahead, capped at 5 s.

    Ahead: in the agent's frame x > 0, heading within 75° of the agent's, and lateral
    overlap |y| < (W_i + W_j) / 2. Gap = x − (L_i + L_j) / 2 (0 if already touching);
    TTC = gap / (v_i − v_j cos Δψ) when closing, else the cap; nothing ahead: the cap.
    xy (..., A, T, 2), yaw / speed / valid (..., A, T), length / width (A,).
    """
    a = xy.shape[-3]
    rows = np.arange(a) if rows is None else np.asarray(rows, dtype=np.int64)
    mxy, myaw, mv, ms = (x[..., rows, :, :] if x.ndim == xy.ndim else x[..., rows, :]
                         for x in (xy, yaw, valid, speed))
    ml, mw = length[rows][:, None], width[rows][:, None]
    best_x = np.full(mv.shape, np.inf)
    ttc = np.full(mv.shape, TTC_CAP_S)
    c, s = np.cos(myaw), np.sin(myaw)
    for j in range(a):
        dx = xy[..., j:j + 1, :, 0] - mxy[..., 0]
        dy = xy[..., j:j + 1, :, 1] - mxy[..., 1]
        x, y = c * dx + s * dy, c * dy - s * dx
        dpsi = wrap_angle(yaw[..., j:j + 1, :] - myaw)
        ahead = (mv & valid[..., j:j + 1, :] & (x > 0) & (np.abs(dpsi) <= TTC_MAX_HEADING)
                 & (np.abs(y) < 0.5 * (mw + width[j])))
        ahead[..., rows == j, :] = False
        nearer = ahead & (x < best_x)
        gap = np.maximum(x - 0.5 * (ml + length[j]), 0.0)
        closing = ms - speed[..., j:j + 1, :] * np.cos(dpsi)
        with np.errstate(divide="ignore", invalid="ignore"):
            t = np.where(closing > 0, gap / closing, TTC_CAP_S)
        ttc = np.where(nearer, np.minimum(t, TTC_CAP_S), ttc)
        best_x = np.where(nearer, x, best_x)
    return MetricResult(np.where(mv, ttc, np.nan), mv.copy())
