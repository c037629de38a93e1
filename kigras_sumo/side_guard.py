"""Steering into others, the guard's third rule: yaw rates whose arc meets a box are masked.

The safe-speed rule looks straight ahead; route keeping lets a vehicle use every lane of
its route. Neither stops it from drifting into the car beside it — measured at the
intersection (2026-12-13): the gridlocks began where a learned car cut into an occupied
neighbouring lane on the approach, or turned into oncoming traffic, and the two boxes
then stood overlapping for the rest of the hour.

Each box is a rectangle (:func:`_boxes_meet`). The target holds a candidate yaw rate at
today's speed, the others keep their velocity (in the target's frame); a yaw rate
conflicts where at 0.5 s or 1 s the target's box comes within ``margin_m`` of another's.
Boxes that going straight would meet too (ahead, or touching already) are the safe-speed
rule's business — braking, not swerving — and mask nothing here.

Gap acceptance, the same check looking back: a box coming from behind beside the target
(a car in the next lane) is checked up to FOLLOWER_S: a lane change must not make it
brake harder than B_SAFE (MOBIL's safety criterion, Kesting, Treiber & Helbing 2007).
Measured on the freeway (2026-12-13, 5 min, ``tools/trace_releases.py freeway``): in 59 of
127 collisions with learned cars a learned car was angled ≥ 5° to its lane (cutting
across), 58 of them rear-ends on a lane. These boxes mask straight on too: a car already
angled across the lane line is steered back.

And looking ahead (:func:`_gap_acceptance` both ways): a lane change must not put the
target behind a slower box of the next lane closer than it could follow — braking harder
than B_SAFE, or within MIN_GAP_M + half a second of its speed. Measured on the freeway
(fifth session, 5 min, seed 0, each collision's geometry over its last 3 s): of the 27
collisions a learned car caused, 22 began with the other car 2.5–7.5 m beside it —
lane changes —, 14 of them with that car ahead and slower: the safe-speed rule saw it
only once the corridor reached it.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import torch

from kigras_sumo.constants import DT_MODEL
from kigras_sumo.route_guard import arc_checkpoints, target_speed
from kigras_sumo.tokens import TokenSet

CHECK_S = 1.0  # checkpoints every 0.5 s up to this …
FOLLOWER_S = 2.0  # … and up to this for boxes coming from behind beside the target,
B_SAFE = 3.0  # … which must not have to brake harder than this (m/s²) for a cut-in …
MIN_GAP_M = 1.0  # … nor come closer than this
STRAIGHT_BEHIND_M = 0.9  # a box from behind within this sideways is straight behind: a
# car's half width, whatever the target's — it was the target's half width, and behind a
# learned van (2.0 m) a SUMO car 1.0 m aside in the next lane, closing at 4–5 m/s from
# 22 m, counted as straight behind: no yaw rate conflicted, the van stayed in its path
# and was hit (freeway, seed 22, 1,089.7 s; SUMO sees the van on its own lane only)


def box_shapes(ts: TokenSet) -> tuple[np.ndarray, ...]:
    """Centres (B, Ka, 2) m, headings (B, Ka) rad, lengths and widths (B, Ka) m of every
    box in the token set (element 0 the target), from its edge vectors (edge 0 runs
    front-left → rear-left, edge 1 rear-left → rear-right)."""
    v = ts.agent_vectors.astype(np.float64)  # (B, Ka, 4, 4)
    centre = v[..., :2].mean(-2)
    e0 = v[..., 0, 2:] - v[..., 0, :2]
    e1 = v[..., 1, 2:] - v[..., 1, :2]
    heading = np.arctan2(-e0[..., 1], -e0[..., 0])
    return centre, heading, np.hypot(*np.moveaxis(e0, -1, 0)), np.hypot(*np.moveaxis(e1, -1, 0))


def _near_boxes(ts: TokenSet, centre: torch.Tensor, speed: np.ndarray
                ) -> tuple[torch.Tensor, torch.Tensor]:
    """(B, N) indices (into the others, 0 … K−1) of the boxes that could be met within
    FOLLOWER_S — the N nearest, N the most any target has within speed · FOLLOWER_S · 2 +
    30 m — and (B, N) bool, which of them are (the rest: padding, masked or out of reach).
    Padding is masked, so a target's counts depend on its own boxes alone, not on how many
    the other targets of its block have (out of reach, a padding box met nothing anyway:
    no count changed on 500 city cars)."""
    dist = centre[:, 1:].norm(dim=-1)
    reach = torch.as_tensor(2.0 * speed * FOLLOWER_S + 30.0, dtype=torch.float32)[:, None]
    inside = torch.as_tensor(ts.agent_mask[:, 1:]) & (dist <= reach)
    n = max(int(inside.sum(1).max()), 1)
    near = torch.where(inside, dist, torch.full_like(dist, float("inf"))).argsort(1)[:, :n]
    return near, torch.gather(inside, 1, near)


def _boxes_meet(d: torch.Tensor, heading_a: torch.Tensor, heading_b: torch.Tensor,
                half_a: tuple[torch.Tensor, ...], half_b: tuple[torch.Tensor, ...],
                margin_m: float) -> np.ndarray:
    """Bool (broadcast shape), numpy: whether box b (centre ``d`` (..., 2) from box a's centre,
    heading ``heading_b``) comes within ``margin_m`` of box a (heading ``heading_a``) —
    the separating-axis test of the two rectangles, each grown by ``margin_m`` along both
    of the other's axes (corners square, not rounded). ``half_a``, ``half_b``: (half
    length, half width) of each, m. Exact where the margin is 0; the corners of a pair of
    boxes meeting at an angle count (three circles of half the width each did not: a van's
    front corner lies 0.41 m outside its circles)."""
    (la, wa), (lb, wb) = half_a, half_b
    ca, sa, cb, sb = (f(h) for h in (heading_a, heading_b) for f in (torch.cos, torch.sin))
    c, s = (ca * cb + sa * sb).abs(), (sa * cb - ca * sb).abs()  # of a − b
    dx, dy = d[..., 0], d[..., 1]

    def within(cos, sin, reach_x, reach_y) -> np.ndarray:  # the arithmetic in torch, the
        # comparisons in numpy (torch 2.13's take eight times as long on the CPU)
        return (((dx * cos + dy * sin).abs().numpy() < (reach_x + margin_m).numpy())
                & ((dy * cos - dx * sin).abs().numpy() < (reach_y + margin_m).numpy()))

    return (within(ca, sa, la + lb * c + wb * s, wa + lb * s + wb * c)
            & within(cb, sb, lb + la * c + wa * s, wb + la * s + wa * c))


def _rear(centre: torch.Tensor, heading: torch.Tensor) -> torch.Tensor:
    """(B, N) bool: which boxes (centres (B, N, 2), headings (B, N), in the
    target's frame) come from behind beside the target — centre behind its centre,
    heading within 45° of its heading, not straight behind it (its centre within
    STRAIGHT_BEHIND_M sideways: a rear-end steering cannot fix). A box overlapping the
    target's width less than that counts: the target reaches into its lane, and is
    steered out of its way (SUMO sees a learned car on the lane of its centre only;
    measured on the freeway, 30 min: 7 of 12 collisions were SUMO's cars running into
    learned cars whose centre sat 1.1–1.5 m off their lane's centre line)."""
    beside = centre[..., 1].abs() > STRAIGHT_BEHIND_M
    return (centre[..., 0] < 0.0) & (torch.cos(heading) > math.cos(math.radians(45.0))) & beside


def _ahead_beside(centre: torch.Tensor, heading: torch.Tensor, ego_width: torch.Tensor,
                  width: torch.Tensor) -> torch.Tensor:
    """(B, N) bool: boxes ahead of the target beside it (another lane, the same way) —
    :func:`_rear`'s mirror."""
    beside = centre[..., 1].abs() > 0.5 * (ego_width + width)
    return (centre[..., 0] > 0.0) & (torch.cos(heading) > math.cos(math.radians(45.0))) & beside


def _compact(keep: torch.Tensor) -> Callable[[torch.Tensor], torch.Tensor]:
    """A gather of the columns of ``keep`` (B, N) bool that are True, first, into as many
    columns n as the row with the most (≥ 1; the rest of a row: padding, its ``keep``
    False): applied to (B, N) or (B, N, C) tensors, gives (B, n) or (B, n, C)."""
    n = max(int(keep.sum(1).max()), 1)
    pick = keep.float().argsort(dim=1, descending=True, stable=True)[:, :n]

    def take(x: torch.Tensor) -> torch.Tensor:
        index = pick if x.dim() == 2 else pick[..., None].expand(-1, -1, x.shape[-1])
        return torch.gather(x, 1, index)
    return take


def _gap_acceptance(points: torch.Tensor, heads: torch.Tensor, speed: np.ndarray,
                    ego_size: tuple[torch.Tensor, torch.Tensor], others: tuple[torch.Tensor, ...],
                    ahead: torch.Tensor, behind: torch.Tensor, margin_m: float) -> torch.Tensor:
    """(B, J) int, per yaw rate the (box, checkpoint) pairs at which its arc (centres
    ``points`` (B, J, K, 2), headings ``heads`` (B, J, K)) puts the target, within a
    box's width, in front of one coming from behind (``behind`` (B, N)) so close that it
    would have to brake harder than B_SAFE, or closer than MIN_GAP_M (MOBIL's safety
    criterion); or behind one ahead (``ahead``) closer than MIN_GAP_M + DT_MODEL · its
    speed, or so close that the target would have to brake harder than B_SAFE — at a
    checkpoint, or passing its side between two. Others:
    (centre, velocity (B, N, 2), length, width (B, N)) at constant velocity. Only the
    boxes beside are computed with."""
    take = _compact(ahead | behind)  # the boxes beside only
    centre, vel, length, width = (take(x) for x in others)
    sign = take(ahead.float()) - take(behind.float())  # +1 ahead, −1 behind, 0 neither
    e_len, e_wid = ego_size  # (B,)
    t = torch.arange(1, points.shape[2] + 1, dtype=torch.float32) * DT_MODEL
    o = centre[:, :, None] + vel[:, :, None] * t[:, None]  # (B, n, K, 2)
    dy = points[:, :, None, :, 1] - o[:, None, :, :, 1]  # (B, J, n, K)
    side = (0.5 * (e_wid[:, None] + width) + margin_m)[:, None, :, None]
    s = sign[:, None, :, None]
    gap = (s * (o[:, None, :, :, 0] - points[:, :, None, :, 0])
           - 0.5 * (length[:, None, :, None] + e_len[:, None, None, None]))
    # the arithmetic in torch, the comparisons in numpy (torch 2.13's: eight times as long)
    passed = gap.numpy() < (-(e_len[:, None] + length)[:, None, :, None]).numpy()  # gone by
    v = torch.as_tensor(speed, dtype=torch.float32)[:, None, None, None]
    dv = (s * (v * torch.cos(heads)[:, :, None] - vel[:, None, :, None, 0])).clamp_min(0.0)
    need = dv * dv / (2.0 * (gap - MIN_GAP_M).clamp_min(0.1))
    close = gap.numpy() < (MIN_GAP_M + (s > 0) * DT_MODEL * v).numpy()
    start = -centre[:, None, :, None, 1]  # (B, 1, n, 1): dy now
    crossed = (torch.cat([start.expand_as(dy[..., :1]), dy[..., :-1]], -1) * dy).numpy() < 0.0
    # crossed: its lane passed between two checkpoints (at 31 m/s, 0.39 rad/s goes 1.5 m
    # sideways in the first 0.5 s and 6 m in the first second: past a car 3.7 m aside)
    hit = (((dy.abs().numpy() < side.numpy()) | crossed) & ~passed
           & (close | (need.numpy() > B_SAFE)) & (s.numpy() != 0))
    return torch.from_numpy(hit.sum((-1, -2)))


def steering_conflicts(ts: TokenSet, yaw_rates: np.ndarray, margin_m: float,
                       shapes: tuple[np.ndarray, ...] | None = None) -> torch.Tensor:
    """(B, J) bool: the yaw rates with more conflicts than the fewest
    (:func:`steering_counts`) — those that would bring the target into another box, or
    cut in front of one coming from behind beside it, or behind one ahead beside it.
    Where every yaw rate conflicts (a car already too close beside), those with the
    fewest conflicts stay open: steering away from it, not any yaw rate at all, as when
    the rule gave up (measured on the freeway: most collisions with SUMO's cars were
    learned cars drifting into the next lane 5–10 m in front of a faster car)."""
    count = steering_counts(ts, yaw_rates, margin_m, shapes)
    return count > count.min(-1, keepdim=True).values


def steering_counts(ts: TokenSet, yaw_rates: np.ndarray, margin_m: float,
                    shapes: tuple[np.ndarray, ...] | None = None,
                    straight: int | None = None) -> torch.Tensor:
    """(B, J) int, per yaw rate (``yaw_rates`` (J,) rad/s, or (B, J) each target its own,
    column ``straight`` straight on — by default the smallest of a (J,)) its conflicts —
    (box, checkpoint) pairs at which it would bring the target into another box within
    CHECK_S, or cut in front of one coming from behind beside it, or behind one ahead
    beside it, within FOLLOWER_S
    (:func:`_gap_acceptance`). A box ahead that going straight meets too counts nothing
    (braking's business); the gap acceptance of the ones beside counts against straight
    on too, so that a car already angled across the lane line steers back. ``shapes``:
    :func:`box_shapes` of ``ts`` if computed. A target's counts at a yaw rate are the same
    whatever the other yaw rates and targets computed with it (padding counts nothing)."""
    centre, heading, length, width = (torch.as_tensor(a, dtype=torch.float32)
                                      for a in shapes or box_shapes(ts))
    speed = target_speed(ts)
    points, heads = arc_checkpoints(speed, np.zeros(len(speed)), yaw_rates, FOLLOWER_S)
    near, valid = _near_boxes(ts, centre, speed)  # (B, N) the boxes within reach
    pick = lambda x: torch.gather(x[:, 1:], 1, near)  # noqa: E731 - (B, Ka) → (B, N)
    vel = torch.as_tensor(ts.agent_velocity[:, 1:], dtype=torch.float32)
    vel = torch.gather(vel, 1, near[..., None].expand(-1, -1, 2))
    c = torch.gather(centre[:, 1:], 1, near[..., None].expand(-1, -1, 2))
    rear = _rear(c, pick(heading))  # (B, N)
    front = _ahead_beside(c, pick(heading), width[:, :1], pick(width))  # (B, N)
    w_o = pick(width)
    gap_kept = _gap_acceptance(points, heads, speed, (length[:, 0], width[:, 0]),
                               (c, vel, pick(length), w_o), front & valid, rear & valid,
                               margin_m)
    met = _meetings(points, heads, speed, (length[:, 0], width[:, 0]),
                    (c, vel, pick(heading), pick(length), w_o), valid, rear,
                    int(np.abs(yaw_rates).argmin()) if straight is None else straight,
                    margin_m)
    return met + gap_kept  # (B, J) conflicts per yaw rate


def _meetings(points: torch.Tensor, heads: torch.Tensor, speed: np.ndarray,
              ego_size: tuple[torch.Tensor, torch.Tensor], others: tuple[torch.Tensor, ...],
              valid: torch.Tensor, rear: torch.Tensor, straight: int, margin_m: float
              ) -> torch.Tensor:
    """(B, J) int, per yaw rate the boxes its arc (``points`` (B, J, K, 2), ``heads``
    (B, J, K), the first CHECK_S of it) brings the target's box within ``margin_m`` of
    (:func:`_boxes_meet`), another box (centre, velocity (B, N, 2), heading, length, width
    (B, N)) moving at constant velocity — unless going straight (yaw rate index
    ``straight``) meets it too and it is not coming from behind beside (``rear``):
    braking's business. Only the boxes that could be met within CHECK_S at all are
    computed with."""
    centre, vel, heading, length, width = others
    e_len, e_wid = ego_size
    v = torch.as_tensor(speed, dtype=torch.float32)[:, None]
    could = centre.norm(dim=-1) <= ((v + vel.norm(dim=-1)) * CHECK_S
                                    + 0.5 * torch.hypot(length, width)
                                    + 0.5 * torch.hypot(e_len, e_wid)[:, None] + margin_m + 0.01)
    could &= valid
    take = _compact(could)
    centre, vel, heading, length, width = (take(x) for x in (centre, vel, heading, length,
                                                               width))
    could, rear = take(could.float()) > 0, take(rear.float()) > 0
    k = round(CHECK_S / DT_MODEL)
    t = torch.arange(1, k + 1, dtype=torch.float32) * DT_MODEL  # (k,)
    moved = centre[:, :, None] + vel[:, :, None] * t[None, None, :, None]  # (B, n, k, 2)
    d = moved[:, None] - points[:, :, None, :k]  # (B, J, n, k, 2)
    ego_half = (0.5 * e_len[:, None, None, None], 0.5 * e_wid[:, None, None, None])
    other_half = (0.5 * length[:, None, :, None], 0.5 * width[:, None, :, None])
    hit = _boxes_meet(d, heads[:, :, None, :k], heading[:, None, :, None], ego_half, other_half,
                      margin_m).any(-1)  # (B, J, n)
    hit &= could.numpy()[:, None, :]
    ahead = hit[:, [straight]] & ~rear.numpy()[:, None]  # in the way of going straight:
    return torch.from_numpy((hit & ~ahead).sum(-1))  # braking's
