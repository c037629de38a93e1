"""The lane fence: no yaw rate that takes the box across the edges of its carriageway.

Route keeping (:mod:`kigras_sumo.route_guard`) keeps the front bumper within 1.6 m of a
centre line of the route, which on the route's outermost lanes lets the box's side reach
0.9 m beyond them — into the oncoming lane of an undivided road. Measured (2026-12-13,
arterial, 15 min): pairs of learned cars in opposite inner lanes drifted to the centre
line, met head-on with their boxes overlapping and stood so until released ``stuck``
(35 releases; each column behind them stood too). Where the carriageway is known — in
SUMO: its lanes that admit the vehicle's class, and the car's lateral place and heading
on its lane — the fence removes every yaw rate that puts a side of the box closer than
``margin_m`` to it (or beyond) both when held for ``horizon_s`` at the current speed and
when held for one decision, then straight on; a car there already keeps only the yaw
rates that violate least.

It also caps how fast a car crosses its lane: no yaw rate that leaves its heading to
the lane (after one decision, the lane's own curvature allowed for) at a sideways speed
above LATERAL_SPEED_MAX or an angle above HEADING_MAX_DEG, unless it turns it back
towards the lane's direction. Measured on 25 US-101 windows (688 tracks above 5 m/s,
heading to the road's mean direction): sideways speed 0.60 / 1.38 / 1.82 m/s at the
90th / 99th / 99.9th percentile, the most any track reached 2.23 m/s; the largest angle
per track 9.4° at its 99th percentile. Learned cars changed lanes at 1.6–2.8 m/s into
the cars they hit (the freeway, fifth session) and stood in jams turned up to 29°
across two lanes.
"""

from __future__ import annotations

import numpy as np
import torch

from kigras_sumo.constants import DT_MODEL

FENCE_HORIZON_S = 1.5  # the arc is checked at every 0.5 s for this long …
FENCE_MARGIN_M = 0.15  # … each side of the box keeps this far inside the edge (two cars
# at 0.3 m beyond each side of a centre line met head-on, measured at the arterial)
FENCE_TOLERANCE_M = 0.1  # beyond it already: the yaw rates within this of the least violation
LATERAL_SPEED_MAX = 2.0  # m/s across the lane: above the human 99.9th percentile (1.82)
HEADING_MAX_DEG = 15.0  # … and at most this turned to the lane, at any speed


def lateral_drift(rel_heading: np.ndarray, speed: np.ndarray, yaw_rates: np.ndarray,
                  horizon_s: float = FENCE_HORIZON_S, hold_s: float | None = None) -> np.ndarray:
    """(B, J, T) sideways displacement (m, + left) of a car at heading ``rel_heading`` (B,)
    rad to its lane and ``speed`` (B,) m/s holding each of ``yaw_rates`` (J,) rad/s, at
    T = horizon_s / DT_MODEL instants 0.5 s apart (constant speed, the CTRA arc) —
    ``hold_s`` (None: the whole horizon) long, then straight on at the heading reached."""
    t = DT_MODEL * np.arange(1, round(horizon_s / DT_MODEL) + 1)  # (T,)
    th, v = rel_heading[:, None, None], speed[:, None, None]
    w = yaw_rates[None, :, None]
    held = t if hold_s is None else np.minimum(t, hold_s)
    turns = np.unique(held)  # how long each turn lasts, once each: the arcs of a turn held
    # for one decision are the same at every instant after it (a third of the sines)
    turning = np.abs(w) > 1e-6
    safe_w = np.where(turning, w, 1.0)
    arc = v * np.where(turning, (np.cos(th) - np.cos(th + safe_w * turns)) / safe_w,
                       turns * np.sin(th))
    heading = np.sin(th + w * turns)  # (B, J, U) sideways part of the heading reached
    if len(turns) < len(held):
        at = np.searchsorted(turns, held)
        arc, heading = arc[..., at], heading[..., at]
    return arc + v * (t - held) * heading


def fence_mask(room_left: np.ndarray, room_right: np.ndarray, rel_heading: np.ndarray,
               curvature: np.ndarray, speed: np.ndarray, yaw_rates: np.ndarray,
               margin_m: float = FENCE_MARGIN_M) -> torch.Tensor:
    """(B, J) bool, the yaw rates removed (never all): those whose arc takes the box's
    left side beyond ``room_left`` (B,) m or its right side beyond ``room_right`` (B,) m
    (the room left now between each side and the carriageway's edge; inf: no fence)
    or closer to it than ``margin_m``; and those that turn the car across its lane
    faster than :func:`heading_cap` allows (``curvature`` (B,) 1/m: the lane's)."""
    edges = _edge_mask(room_left, room_right, rel_heading, speed, yaw_rates, margin_m)
    both = edges | heading_cap(rel_heading, curvature, speed, yaw_rates)
    return torch.where(both.all(-1, keepdim=True), edges, both)


def heading_cap(rel_heading: np.ndarray, curvature: np.ndarray, speed: np.ndarray,
                yaw_rates: np.ndarray) -> torch.Tensor:
    """(B, J) bool: yaw rates whose heading to the lane after one decision — ``rel_heading``
    (B,) rad now, the lane turning by ``curvature`` (B,) 1/m × the distance driven — is
    beyond the cap (sideways speed LATERAL_SPEED_MAX, angle HEADING_MAX_DEG) and no nearer
    the lane's direction than now (beyond it, a car turns back). Never all: turning back
    is always allowed."""
    v = np.maximum(speed, 0.0)[:, None]
    after = rel_heading[:, None] + (yaw_rates[None] - curvature[:, None] * v) * DT_MODEL
    cap = np.minimum(np.radians(HEADING_MAX_DEG),
                     np.arcsin(np.minimum(LATERAL_SPEED_MAX / np.maximum(v, 1e-3), 1.0)))
    return torch.as_tensor((np.abs(after) > cap) & (np.abs(after) >= np.abs(rel_heading)[:, None]))


def _edge_mask(room_left: np.ndarray, room_right: np.ndarray, rel_heading: np.ndarray,
                speed: np.ndarray, yaw_rates: np.ndarray, margin_m: float) -> torch.Tensor:
    """(B, J) bool: the carriageway-edge half of :func:`fence_mask` (never all). A yaw rate
    stays on the carriageway if held for the horizon or if held for one decision and then
    straight on: a car that has to steer back to its lane has a way to the next decision
    (traced on the freeway, seed 1 at 1,912 s: a car 1.3 m left of its lane's centre, the
    carriageway's edge 1.6 m to its right, could not steer right, since held for 1.5 s
    every right turn left the road — and turned left in front of a car 6 m/s faster)."""
    v = np.maximum(speed, 0.0)
    over = np.minimum(*(_beyond(lateral_drift(rel_heading, v, yaw_rates, hold_s=h),
                                room_left, room_right, margin_m) for h in (None, DT_MODEL)))
    over = np.where(np.isfinite(over), over, -np.inf)
    least = over.min(-1, keepdims=True)
    return torch.as_tensor(over > np.where(least > 0.0, least + FENCE_TOLERANCE_M, 0.0))


def _beyond(drift: np.ndarray, room_left: np.ndarray, room_right: np.ndarray,
            margin_m: float) -> np.ndarray:
    """(B, J) how far (m) the ``drift`` (B, J, T) takes a side beyond the margin of its edge
    at the worst instant (≤ 0: inside)."""
    return np.maximum(drift - room_left[:, None, None],
                      -drift - room_right[:, None, None]).max(-1) + margin_m
