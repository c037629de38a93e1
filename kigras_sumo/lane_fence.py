"""The lane fence: no yaw rate that takes the box across the edges of its carriageway.

Route keeping (:mod:`kigras_sumo.route_guard`) keeps the front bumper within 1.6 m of a
centre line of the route, which on the route's outermost lanes lets the box's side reach
0.9 m beyond them — into the oncoming lane of an undivided road. Measured (2026-12-13,
arterial, 15 min): pairs of learned cars in opposite inner lanes drifted to the centre
line, met head-on with their boxes overlapping and stood so until released ``stuck``
(35 releases; each column behind them stood too). Where the carriageway is known — in
SUMO: its lanes that admit the vehicle's class, and the car's lateral place and heading
on its lane — the fence removes every yaw rate whose arc, held for ``horizon_s`` at the
current speed, puts a side of the box closer than ``margin_m`` to it (or beyond); a car
there already keeps only the yaw rates that violate least.
"""

from __future__ import annotations

import numpy as np
import torch

from kigras_sumo.constants import DT_MODEL

FENCE_HORIZON_S = 1.5  # the arc is checked at every 0.5 s for this long …
FENCE_MARGIN_M = 0.15  # … each side of the box keeps this far inside the edge (two cars
# at 0.3 m beyond each side of a centre line met head-on, measured at the arterial)
FENCE_TOLERANCE_M = 0.1  # beyond it already: the yaw rates within this of the least violation


def lateral_drift(rel_heading: np.ndarray, speed: np.ndarray, yaw_rates: np.ndarray,
                  horizon_s: float = FENCE_HORIZON_S) -> np.ndarray:
    """(B, J, T) sideways displacement (m, + left) of a car at heading ``rel_heading`` (B,)
    rad to its lane and ``speed`` (B,) m/s holding each of ``yaw_rates`` (J,) rad/s, at
    T = horizon_s / DT_MODEL instants 0.5 s apart (constant speed, the CTRA arc)."""
    t = DT_MODEL * np.arange(1, round(horizon_s / DT_MODEL) + 1)  # (T,)
    th, v = rel_heading[:, None, None], speed[:, None, None]
    w = yaw_rates[None, :, None]
    turning = np.abs(w) > 1e-6
    safe_w = np.where(turning, w, 1.0)
    arc = (np.cos(th) - np.cos(th + safe_w * t)) / safe_w
    return v * np.where(turning, arc, t * np.sin(th))


def fence_mask(room_left: np.ndarray, room_right: np.ndarray, rel_heading: np.ndarray,
               speed: np.ndarray, yaw_rates: np.ndarray, margin_m: float = FENCE_MARGIN_M
               ) -> torch.Tensor:
    """(B, J) bool, the yaw rates removed (never all): those whose arc takes the box's
    left side beyond ``room_left`` (B,) m or its right side beyond ``room_right`` (B,) m
    (the room left now between each side and the carriageway's edge; inf: no fence)
    or closer to it than ``margin_m``."""
    drift = lateral_drift(rel_heading, np.maximum(speed, 0.0), yaw_rates)
    over = np.maximum(drift - room_left[:, None, None],
                      -drift - room_right[:, None, None]).max(-1) + margin_m  # (B, J)
    over = np.where(np.isfinite(over), over, -np.inf)
    least = over.min(-1, keepdims=True)
    return torch.as_tensor(over > np.where(least > 0.0, least + FENCE_TOLERANCE_M, 0.0))
