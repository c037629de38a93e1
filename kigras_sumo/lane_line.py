"""The lane line in slow traffic: no creeping over it into an occupied next lane.

The carriageway fence (:mod:`kigras_sumo.lane_fence`) keeps a box on its road; steering
clear (:mod:`kigras_sumo.side_guard`) looks one second ahead. Neither stops a learned car
in a queue from crossing its lane line at walking pace: the model turns a few degrees,
then holds yaw rate 0 (at low speed, yaw rate ≈ 0 is what it learned whatever the
heading), and the held heading carries the box sideways by a few centimetres a
decision, never into another box within the next second — until it is half in the next
lane beside a car there. Measured on SUMO's own ``tools/game/ramp`` (400 s, a jam on a
three-lane motorway, thirty-first session): 5 collisions with learned cars in 60 driven
km, every one between neighbouring lanes at ≤ 5.3 m/s, the learned car 1.46–1.58 m off
its lane's centre (its lane 3.2 m wide), held at 3–8° to it with yaw rate 0 for 2–10 s
before (``tools/trace_guard.py``).

Below SETTLE_SPEED, where a box is beside in the next lane (within BESIDE_GAP_M
bumper to bumper ahead or behind), the yaw rates whose arc — held for the fence's
horizon, or held one decision and then straight on — takes the box's side more than
LINE_ALLOWANCE_M over that lane's line are removed; where it is over it already, those
that take it farther over than now. Never all: the least-violating stay. A car whose lane
does not lead on along its route (it must change lanes) has no line rule: the caller
gives it no line room (inf).
"""

from __future__ import annotations

import numpy as np
import torch

from kigras_sumo.constants import DT_MODEL
from kigras_sumo.lane_fence import lateral_drift
from kigras_sumo.side_guard import box_shapes
from kigras_sumo.tokens import TokenSet

SETTLE_SPEED = 6.0  # m/s: slower than this, no crossing into an occupied next lane …
LINE_ALLOWANCE_M = 0.3  # … beyond this of the box's side over the line …
BESIDE_GAP_M = 5.0  # … where a box there is within this ahead or behind, bumper to bumper
NEXT_LANE_M = 3.5  # the strip beyond the line counted as the next lane (m)
LINE_TOLERANCE_M = 0.02  # over the line already: no farther than now plus this


def occupied_sides(ts: TokenSet, line_left: np.ndarray, line_right: np.ndarray
                   ) -> tuple[np.ndarray, np.ndarray]:
    """(B,) bool each: whether a box of the token set reaches into the next lane on the
    left / right of each target — the strip NEXT_LANE_M wide beyond its lane line, the
    line ``line_*`` (B,) m beyond the target's side (inf: unknown, never occupied) —
    within BESIDE_GAP_M ahead or behind, bumper to bumper."""
    centre, _, length, width = box_shapes(ts)
    x, y = centre[:, 1:, 0], centre[:, 1:, 1]  # (B, K−1) in the target's frame, y left
    half_w = 0.5 * width[:, 1:]
    near = ts.agent_mask[:, 1:] & (
        np.abs(x) < 0.5 * (length[:, :1] + length[:, 1:]) + BESIDE_GAP_M)
    to_left = (line_left + 0.5 * width[:, 0])[:, None]  # target centre → its left line
    to_right = (line_right + 0.5 * width[:, 0])[:, None]
    left = near & (y + half_w > to_left) & (y - half_w < to_left + NEXT_LANE_M)
    right = near & (-y + half_w > to_right) & (-y - half_w < to_right + NEXT_LANE_M)
    return left.any(1), right.any(1)


def line_mask(ts: TokenSet, line_left: np.ndarray, line_right: np.ndarray,
              rel_heading: np.ndarray, speed: np.ndarray, yaw_rates: np.ndarray
              ) -> torch.Tensor:
    """(B, J) bool, the yaw rates removed (see the module docstring; never all):
    ``line_left`` / ``line_right`` (B,) m between each side of the box and its lane's
    line (negative: over it; inf: no rule), ``rel_heading`` (B,) rad to the lane,
    ``speed`` (B,) m/s, ``yaw_rates`` (J,) rad/s."""
    out = np.zeros((len(speed), len(yaw_rates)), dtype=bool)
    slow = np.flatnonzero((speed < SETTLE_SPEED)
                          & (np.isfinite(line_left) | np.isfinite(line_right)))
    if len(slow):  # the rule's rows only: the others' boxes and arcs are not computed
        left, right = occupied_sides(ts.rows(slow), line_left[slow], line_right[slow])
        rows = slow[left | right]
        room_l = np.where(left, line_left[slow] + LINE_ALLOWANCE_M, np.inf)[left | right]
        room_r = np.where(right, line_right[slow] + LINE_ALLOWANCE_M, np.inf)[left | right]
        if len(rows):
            out[rows] = _shut(room_l, room_r, rel_heading[rows],
                              np.maximum(speed[rows], 0.0), yaw_rates)
    return torch.as_tensor(out)


def _shut(room_l: np.ndarray, room_r: np.ndarray, rel_heading: np.ndarray, speed: np.ndarray,
          yaw_rates: np.ndarray) -> np.ndarray:
    """(R, J) bool, :func:`line_mask` of the rows with a line to keep to: ``room_*`` (R,) m
    to the allowance beyond each line (inf: none on that side)."""
    over = np.minimum(*(_beyond_line(lateral_drift(rel_heading, speed, yaw_rates, hold_s=h),
                                     room_l, room_r) for h in (None, DT_MODEL)))
    now = np.maximum(-room_l, -room_r)[:, None]  # over the allowance now (m)
    masked = over > np.maximum(now, 0.0) + LINE_TOLERANCE_M
    least = over.min(-1, keepdims=True)
    return np.where(masked.all(-1, keepdims=True), over > least + LINE_TOLERANCE_M, masked)


def _beyond_line(drift: np.ndarray, room_l: np.ndarray, room_r: np.ndarray) -> np.ndarray:
    """(B, J) how far (m) the ``drift`` (B, J, T) takes a side beyond its room at the worst
    instant (≤ 0: inside; −inf: no rule on either side)."""
    with np.errstate(invalid="ignore"):
        over = np.maximum(drift - room_l[:, None, None], -drift - room_r[:, None, None]).max(-1)
    return np.where(np.isnan(over), -np.inf, over)
