"""An optional safety guard: Krauss's safe speed as a ceiling on the learned acceleration.

The learned model proposes, the guard disposes: before sampling, every action whose
acceleration would take the vehicle above the speed from which it can still stop behind
what is ahead of it (SUMO's Krauss safe speed,
``v_safe = −b·τ + √((b·τ)² + v_lead² + 2·b·(gap − min_gap))``) is removed; when nothing
is left, the strongest braking remains. Its lateral half, route keeping
(``keep_route``, :mod:`kigras_sumo.route_guard`), removes the yaw rates that would take
the front bumper off the vehicle's route within 1.5 s.

"What is ahead" is read from the very token set the model sees (its frame, its agents,
within its 50 m — at 19 m/s a stopped car 50 m ahead is about the last one it can still
stop for at 4.5 m/s²; in SUMO the leader along the vehicle's lanes is added, see
:func:`guard_logits`):
the nearest box, vehicle or pedestrian, whose extent in the target's frame overlaps the
target's lane corridor (its half-width plus a margin) in front of it; that box's speed
along the target's heading is the leader speed (0 if it comes towards the target).
Boxes are taken by their axis-aligned extent in the target's frame; one heading well
away from the target (crossing, turning, oncoming) counts only when it is imminent —
without that filter guarded cars at a junction wait for each other (measured: 96 of 111
still standing after an hour at the intersection).

The guard is off by default (realism studies measure the model as it is); ``kigras-sumo
run --guard`` turns it on, and the summary says how often it had to intervene.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from kigras_sumo.actions import ActionVocab
from kigras_sumo.constants import DT_MODEL
from kigras_sumo.route_guard import curve_speed, off_route
from kigras_sumo.tokens import TokenSet


@dataclass(frozen=True)
class GuardConfig:
    """decel: braking both follower and leader can apply, m/s² (SUMO's default 4.5);
    reaction_s: the follower's reaction time, s (one decision); min_gap: the standstill
    gap kept, m; corridor_m: lateral margin beyond both half-widths, m."""

    decel: float = 4.5
    reaction_s: float = DT_MODEL
    min_gap: float = 1.0
    corridor_m: float = 0.3
    same_direction_deg: float = 45.0  # boxes heading further away than this from ours …
    imminent_s: float = 1.0  # … count only within speed · imminent_s + 5 m (crossing)
    keep_route: bool = True  # route keeping (kigras_sumo.route_guard): the lateral half
    route_margin_m: float = 1.6  # front bumper within this of a route centre line …
    route_heading_deg: float = 60.0  # … running within this of the vehicle's heading …
    route_horizon_s: float = 1.5  # … at every 0.5 s while the yaw rate is held this long
    route_tolerance_m: float = 0.1  # off the route already: the least-violating yaw rates
    curve_lateral_accel: float = 3.0  # bends of the route taken at most this, m/s² …
    curve_decel: float = 2.0  # … slowing for them at most this, m/s² (keep_route only)

    def __post_init__(self) -> None:
        if not (self.decel > 0 and self.reaction_s > 0 and self.min_gap >= 0
                and self.corridor_m >= 0 and 0 <= self.same_direction_deg <= 180
                and self.imminent_s >= 0):
            raise ValueError("GuardConfig: decel, reaction_s > 0; min_gap, corridor_m, "
                             "imminent_s ≥ 0; 0 ≤ same_direction_deg ≤ 180")
        if not (self.route_margin_m > 0 and 0 < self.route_heading_deg <= 180
                and self.route_horizon_s >= DT_MODEL and self.route_tolerance_m >= 0
                and self.curve_lateral_accel > 0 and self.curve_decel > 0):
            raise ValueError("GuardConfig: route_margin_m > 0, 0 < route_heading_deg ≤ 180, "
                             f"route_horizon_s ≥ {DT_MODEL}, route_tolerance_m ≥ 0, curve_* > 0")


def leader_ahead(ts: TokenSet, corridor_m: float, cfg: GuardConfig | None = None
                 ) -> tuple[np.ndarray, np.ndarray]:
    """For each of the B targets: the gap (m) from its front to the nearest box ahead in
    its corridor (inf if none; 0 if one already overlaps it) and that box's speed along
    the target's heading (m/s, ≥ 0). Both (B,) float64.

    With ``cfg``, a box heading more than ``same_direction_deg`` away from the target
    (crossing, turning, oncoming: at a junction the straight corridor meets them all)
    counts only when it is imminent, within speed · ``imminent_s`` + 5 m."""
    ego = ts.agent_vectors[:, 0, :, :2]  # (B, 4, 2) corners, axis-aligned in its frame
    half_len = np.abs(ego[..., 0]).max(-1)
    half_wid = np.abs(ego[..., 1]).max(-1) + corridor_m
    corners = ts.agent_vectors[:, 1:, :, :2].astype(np.float64)  # (B, K, 4, 2)
    x_lo, x_hi = corners[..., 0].min(-1), corners[..., 0].max(-1)
    y_lo, y_hi = corners[..., 1].min(-1), corners[..., 1].max(-1)
    in_lane = (y_hi > -half_wid[:, None]) & (y_lo < half_wid[:, None])
    ahead = ts.agent_mask[:, 1:] & in_lane & (x_hi > 0.0)
    gap = np.maximum(x_lo - half_len[:, None], 0.0)
    if cfg is not None:  # edge 0 runs front-left → rear-left: minus its direction = heading
        edge = ts.agent_vectors[:, 1:, 0].astype(np.float64)  # (B, K, 4)
        cos = -(edge[..., 2] - edge[..., 0]) / np.maximum(
            np.hypot(edge[..., 2] - edge[..., 0], edge[..., 3] - edge[..., 1]), 1e-9)
        v = np.maximum(ts.agent_velocity[:, 0, 0].astype(np.float64), 0.0)
        near = gap <= (v * cfg.imminent_s + 5.0)[:, None]
        ahead &= (cos >= np.cos(np.radians(cfg.same_direction_deg))) | near
    gap = np.where(ahead, gap, np.inf)
    k = gap.argmin(-1)
    rows = np.arange(len(k))
    v_lead = np.maximum(ts.agent_velocity[rows, 1 + k, 0].astype(np.float64), 0.0)
    return gap[rows, k], np.where(np.isfinite(gap[rows, k]), v_lead, 0.0)


def safe_speed(gap: np.ndarray, v_lead: np.ndarray, cfg: GuardConfig) -> np.ndarray:
    """Krauss's safe speed (B,) m/s for gaps (B,) m and leader speeds (B,) m/s."""
    g = np.maximum(gap - cfg.min_gap, 0.0)
    bt = cfg.decel * cfg.reaction_s
    with np.errstate(invalid="ignore"):
        v = -bt + np.sqrt(bt * bt + v_lead ** 2 + 2.0 * cfg.decel * g)
    return np.where(np.isfinite(gap), v, np.inf)


def guard_logits(logits: torch.Tensor, ts: TokenSet, cfg: GuardConfig,
                 vocab: ActionVocab = ActionVocab(),
                 leaders: tuple[np.ndarray, np.ndarray] | None = None
                 ) -> tuple[torch.Tensor, torch.Tensor]:
    """Logits (B, A) with the unsafe actions set to −inf, and the probability mass (B,)
    the model had put on them (0 where the guard left the choice alone).

    ``leaders``: more (gap (B,) m, speed (B,) m/s) leaders known by other means — in SUMO,
    the leader along the vehicle's lanes beyond the tokens' 50 m; the slower safe speed
    of the two rules."""
    gap, v_lead = leader_ahead(ts, cfg.corridor_m, cfg)
    v_safe = safe_speed(gap, v_lead, cfg)
    if leaders is not None:
        v_safe = np.minimum(v_safe, safe_speed(*leaders, cfg))
    if cfg.keep_route:
        v_safe = np.minimum(v_safe, curve_speed(ts, cfg.curve_lateral_accel, cfg.curve_decel))
    v = ts.agent_velocity[:, 0, 0].astype(np.float64)
    a_max = (v_safe - v) / DT_MODEL  # (B,) m/s², inf = free road
    accel = torch.as_tensor(vocab.accel_values, dtype=logits.dtype, device=logits.device)
    accel = accel.repeat_interleave(vocab.num_yaw_rate)  # (A,) per action id
    unsafe = accel[None] > torch.as_tensor(a_max, dtype=logits.dtype,
                                           device=logits.device)[:, None]
    unsafe &= accel[None] > accel.min()  # the strongest braking always remains
    if cfg.keep_route:  # never every yaw rate: some column of the strongest braking remains
        lateral = off_route(ts, vocab.yaw_rate_values, cfg.route_margin_m,
                            cfg.route_heading_deg, cfg.route_horizon_s, cfg.route_tolerance_m)
        unsafe |= lateral.to(logits.device).repeat(1, vocab.num_accel)
    removed = (torch.softmax(logits.float(), -1) * unsafe).sum(-1)
    return logits.masked_fill(unsafe, float("-inf")), removed
