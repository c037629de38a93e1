"""Route keeping, the guard's lateral half: yaw rates that would leave the route are masked.

Measured first (2026-12-13, intersection, 5 min, no guard): 24 of 42 driven vehicles
left the road, most of them turning the wrong way or drifting off in the junction; with
the safe-speed guard alone the vehicles that had wandered into the junction at odd angles
then stood there and gridlocked it. The model reads the on-route flags (clearing them
costs +0.25 nats at the intersection, ``tools/probe_context.py``) but not well enough.

The rule, on the very token set the model sees: hold a candidate yaw rate ω (and today's
speed) for ``horizon_s``; at each checkpoint (every 0.5 s) the front bumper — SUMO's
reference point, the one it maps to a lane — must lie within ``route_margin_m`` of a centre
line of the vehicle's route (``map_on_route``) that runs within ``route_heading_deg`` of
its heading there. A checkpoint beyond the farthest route point ahead in the tokens is not
checked (the route's end, or where the tokens' map pieces stop: lanes behind the target
count towards their 50 m too — measured on the freeway, a coverage that counted them made a
car at 26 m/s in the middle of its lane yank right at 0.48 rad/s where the pieces ahead
stopped at 32 m). A yaw rate's violation is the worst checkpoint's distance beyond the
margin; the allowed yaw rates are those without violation, or, when every one violates (the
vehicle is off its route already), those within ``tolerance_m`` of the least violation — so
the guard steers back. A target without route pieces in its tokens is left alone.

Costs B · yaw rates · checkpoints · route segments distances, in torch (their comparisons
in numpy) — for the yaw rates the carriageway fence leaves open (``asked``: 11 of 63 a car
on average on ``bench_cosim``'s city; the hard rules remove the fenced ones anyway, and the
least violation is the least among those open — a car whose route-best yaw rate is fenced
steers back as well as the fence lets it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import torch

from kigras_sumo.constants import DT_MODEL
from kigras_sumo.parallel import SPLIT_ROWS, row_blocks, row_workers, thread_map
from kigras_sumo.tokens import TokenSet
from kigras_sumo.types import MapType

NO_MATCH = 1e3  # violation (m) of a checkpoint without any same-direction route segment


def _in_reach(ts: TokenSet, reach: np.ndarray) -> np.ndarray:
    """(B, M·V) bool: the on-route centre-line vectors of each target with an end within
    ``reach`` (B,) m of it — their distances computed for those vectors only (a fifth)."""
    b, m, v, _ = ts.map_vectors.shape
    keep = (ts.vector_mask & (ts.map_on_route & (ts.map_type == MapType.LANE_CENTRE))[..., None]
            ).reshape(b, m * v)
    rows, cols = np.nonzero(keep)
    seg = ts.map_vectors.reshape(b, m * v, 4)[rows, cols]  # (K, 4)
    near = np.minimum(np.hypot(seg[:, 0], seg[:, 1]), np.hypot(seg[:, 2], seg[:, 3]))
    keep[rows, cols] = near <= reach[rows]
    return keep


def _reach(ts: TokenSet, margin_m: float, horizon_s: float) -> np.ndarray:
    """(B,) m: how far route keeping looks for route segments around each target."""
    return target_speed(ts) * horizon_s + half_length(ts) + margin_m + 5.0


def target_speed(ts: TokenSet) -> np.ndarray:
    """(B,) float64 m/s, each target's speed (≥ 0)."""
    return np.maximum(ts.agent_velocity[:, 0, 0].astype(np.float64), 0.0)


def half_length(ts: TokenSet) -> np.ndarray:
    """(B,) float64 m, each target's half length (its box's farthest x)."""
    return np.abs(ts.agent_vectors[:, 0, :, 0]).max(-1).astype(np.float64)


@dataclass(frozen=True)
class RouteSegments:
    """The on-route centre-line vectors of B targets within their reach, compacted to the
    front of S columns (S: the most any target has, at least 1), in each target's frame:
    start points (B, S, 2) and direction vectors (B, S, 2) m float32, mask (B, S) bool,
    and which end where the lane known stops (B, S) bool (:func:`_open_pieces`)."""

    start: torch.Tensor
    direction: torch.Tensor
    mask: torch.Tensor
    open_end: torch.Tensor

    def rows(self, rows: np.ndarray) -> RouteSegments:
        """Those ``rows`` (B',) int, trimmed to their own most segments."""
        r = torch.from_numpy(rows)  # index_select: a quarter of x[r]'s time in torch 2.13
        s = max(int(self.mask.numpy()[rows].sum(1).max()), 1) if len(rows) else 1
        return RouteSegments(*(x[:, :s].index_select(0, r) for x in (
            self.start, self.direction, self.mask, self.open_end)))


def route_segments(ts: TokenSet, reach: np.ndarray) -> RouteSegments:
    """The :class:`RouteSegments` of each target within ``reach`` (B,) m of it."""
    b, m, v, _ = ts.map_vectors.shape
    seg = ts.map_vectors.reshape(b, m * v, 4)
    keep = _in_reach(ts, reach)
    s = max(int(keep.sum(1).max(initial=0)), 1)
    order = np.argsort(~keep, axis=1, kind="stable")[:, :s]
    seg = torch.from_numpy(seg[np.arange(b)[:, None], order].astype(np.float32, copy=False))
    mask = torch.from_numpy(np.take_along_axis(keep, order, 1))
    opened, last = _open_pieces(ts)  # at the kept vectors: the last of a piece left open
    at = (np.arange(b)[:, None], order // v)
    open_end = torch.from_numpy(opened[at] & (last[at] == order % v)) & mask
    return RouteSegments(seg[..., :2], seg[..., 2:] - seg[..., :2], mask, open_end)


def _open_pieces(ts: TokenSet) -> tuple[np.ndarray, np.ndarray]:
    """(B, M) bool, the on-route centre-line pieces where no other such piece of the
    tokens begins within 0.5 m of their end — where the lane known ahead stops (the
    tokens' pieces run out, or the route ends) —, and (B, M) int, the last vector of those
    pieces. Computed on the route's pieces only, compacted (a fifth of the pieces on
    bench_cosim's city: 2–24 a target, median 12, of 64)."""
    b, m, v, _ = ts.map_vectors.shape
    route = ts.map_on_route & (ts.map_type == MapType.LANE_CENTRE) & ts.vector_mask[..., 0]
    cols = np.argsort(~route, axis=1, kind="stable")[:, :max(int(route.sum(1).max(initial=0)), 1)]
    at = (np.arange(b)[:, None], cols)  # row-wise gathers by fancy index
    vec, on = ts.map_vectors[at], route[at]  # (B, R, V, 4), (B, R): the route's, padding
    n = np.maximum(ts.vector_mask[at].sum(-1), 1) - 1
    end = np.take_along_axis(vec, n[..., None, None], 2)[:, :, 0, 2:]  # (B, R, 2) last ends
    start = np.where(on[..., None], vec[:, :, 0, :2], np.inf)  # (B, R, 2)
    dx = end[:, :, None, 0] - start[:, None, :, 0]  # (B, R, R): piece i's end − j's start
    dy = end[:, :, None, 1] - start[:, None, :, 1]
    continued = (dx * dx + dy * dy < 0.25).any(-1)  # another route piece begins there
    opened, last = np.zeros((b, m), bool), np.zeros((b, m), np.int64)
    opened[at], last[at] = on & ~continued, n  # padding (not on the route): stays closed
    return opened, last


def arc_checkpoints(speed: np.ndarray, half_length: np.ndarray, yaw_rates: np.ndarray,
                    horizon_s: float) -> tuple[torch.Tensor, torch.Tensor]:
    """Front-bumper positions (B, J, K, 2) m and headings (B, J, K) rad, in each target's
    frame, after holding each of the J yaw rates (rad/s; (J,) for every target or (B, J)
    each its own) at constant ``speed`` (B,) m/s for k · 0.5 s, k = 1 … K (K = horizon /
    0.5 s). Each arc's numbers depend on its own speed and yaw rate only."""
    t = torch.arange(1, max(round(horizon_s / DT_MODEL), 1) + 1, dtype=torch.float64) * DT_MODEL
    w = torch.as_tensor(yaw_rates, dtype=torch.float64)
    w = w[None, :, None] if w.dim() == 1 else w[:, :, None]  # (1 or B, J, 1)
    v = torch.as_tensor(speed, dtype=torch.float64)[:, None, None]  # (B, 1, 1)
    head = w * t  # (1, J, K)
    small = w.abs() < 1e-6
    safe = torch.where(small, torch.ones_like(w), w)
    x = torch.where(small, v * t, v * torch.sin(head) / safe)
    y = torch.where(small, 0.5 * v * w * t * t, v * (1 - torch.cos(head)) / safe)
    h = torch.as_tensor(half_length, dtype=torch.float64)[:, None, None]
    x, y = x + h * torch.cos(head), y + h * torch.sin(head)
    return torch.stack([x, y], -1).float(), head.expand(x.shape).float()


ROW_BLOCK = 48  # targets per pass: (block, S, J·K) tensors stay in the caches, and S is
# the block's own most segments (measured on 386 SUMO city cars, one thread: 129 ms in one
# pass, 71 ms in blocks of 32; on the 405- and 300-car captures of the twenty-second
# session, heap retained, blocks of 24 / 32 / 48 / 64 / 96: 39.0 / 38.9 / 36.1 / 45.3 /
# 35.2 and 22.7 / 21.2 / 19.6 / 18.4 / 19.0 ms, best of 10 — 32 to 96 alike within this
# host's noise; the same results to the bit)


def route_violation(ts: TokenSet, yaw_rates: np.ndarray, margin_m: float, heading_deg: float,
                    horizon_s: float, block: int = ROW_BLOCK, asked: np.ndarray | None = None
                    ) -> tuple[torch.Tensor, torch.Tensor]:
    """Per target and yaw rate: how far (m) the worst checkpoint lies beyond ``margin_m``
    of a same-direction route centre line, (B, J) float32 ≥ 0 — inf where ``asked`` (B, J)
    bool is False (None: every yaw rate asked) —; and whether the target has any route
    segment in its tokens, (B,) bool. Each target's asked yaw rates are compacted to the
    front (a row's result depends on its own row and yaw rate only: the same numbers as
    asking all); the segments and the arcs found for the batch at once, the distances
    ``block`` targets at a time, in order of their asked yaw rates and segments (a block
    pads to its busiest row), the blocks spread over torch's threads."""
    segs = route_segments(ts, _reach(ts, margin_m, horizon_s))
    b, j = len(ts.map_mask), len(yaw_rates)
    asked = np.ones((b, j), bool) if asked is None else np.asarray(asked)
    count = asked.sum(1)
    cols = np.argsort(~asked, axis=1, kind="stable")[:, :max(int(count.max(initial=0)), 1)]
    points, heads = arc_checkpoints(target_speed(ts), half_length(ts),
                                    np.asarray(yaw_rates)[cols], horizon_s)  # (B, J', K, …)
    order = np.lexsort((segs.mask.sum(1).numpy(), count))  # by yaw rates, then segments
    blocks = [order[r] for r in row_blocks(len(order), block)] or [order]

    def part(r: np.ndarray) -> tuple[torch.Tensor, torch.Tensor]:
        n = max(int(count[r].max(initial=0)), 1)  # the block's own most asked yaw rates
        at = torch.from_numpy(r)
        return _violation(points[:, :n].index_select(0, at), heads[:, :n].index_select(0, at),
                          segs.rows(r), margin_m, heading_deg)

    parts = thread_map(part, blocks, row_workers(len(order), SPLIT_ROWS))
    viol = np.full((b, j), np.inf, np.float32)
    for r, (v, _) in zip(blocks, parts, strict=True):
        n = v.shape[1]
        viol[r[:, None], cols[r, :n]] = np.where(asked[r[:, None], cols[r, :n]], v.numpy(),
                                                 np.inf)
    has = torch.zeros(b, dtype=torch.bool)
    has[torch.from_numpy(order)] = torch.cat([h for _, h in parts])
    return torch.from_numpy(viol), has


def _violation(points: torch.Tensor, heads: torch.Tensor, segs: RouteSegments,
               margin_m: float, heading_deg: float) -> tuple[torch.Tensor, torch.Tensor]:
    """:func:`route_violation` of B targets in one pass: their checkpoints ``points``
    (B, J, K, 2) and ``heads`` (B, J, K) (:func:`arc_checkpoints`), their ``segs``.

    The (B, S, JK) arithmetic in torch, its comparisons in numpy on the same memory: torch
    2.13's float comparisons take eight times numpy's time on this CPU, its clamps a
    quarter (measured on 266,112 float32: ``x < 0.5`` 0.18 against 0.023 ms, ``max(x, 0)``
    0.033 against 0.137)."""
    start, direction, mask, open_end = segs.start, segs.direction, segs.mask, segs.open_end
    b, j, k, _ = points.shape
    length = direction.norm(dim=-1).clamp_min(1e-6)  # (B, S)
    ux, uy = direction[..., 0] / length, direction[..., 1] / length
    ax, ay = start[..., 0], start[..., 1]
    # along / across each segment, as batched matrix products: [u; −a·u] · [x, y, 1], laid
    # out (B, S, JK): the minimum over the segments is one vectorised pass across them
    p = torch.cat([points.reshape(b, j * k, 2), torch.ones(b, j * k, 1)], -1).transpose(1, 2)
    along, across = (torch.cat([torch.stack([ux, uy, -(ax * ux + ay * uy)], -1),
                                torch.stack([uy, -ux, -(ax * uy - ay * ux)], -1)], 1) @ p
                     ).split(len(ux[0]), 1)  # (B, S, JK) each, from one product
    past = along - along.clamp_min(0.0).minimum(length[..., None])  # (clamp with tensor
    # bounds: 0.23 against 0.09 ms a block)
    dist2 = past.mul_(past).addcmul_(across, across)  # past either end, and across
    # same direction: cos(heading − segment's) ≥ cos(limit); a padding segment's direction
    # counts as 0 — its cosine 0 is below the limit (< 90°) — so the mask costs no pass
    limit = math.cos(math.radians(heading_deg))
    on = mask.to(ux.dtype) if limit > 0.0 else torch.ones_like(ux)
    h = heads.reshape(b, 1, j * k)
    other = (torch.stack([ux * on, uy * on], -1) @ torch.cat([torch.cos(h), torch.sin(h)], 1)
             ).numpy() < limit  # (B, S, JK): no match
    if limit <= 0.0:
        other |= ~mask.numpy()[..., None]
    worst = torch.where(torch.from_numpy(other), NO_MATCH ** 2, dist2).amin(1)
    worst = (worst.sqrt_() - margin_m).clamp_min_(0.0).numpy()  # (B, JK)
    worst[_past_open_end(along.numpy(), across.numpy(), length.numpy(), other,
                         open_end.numpy(), margin_m)] = 0.0
    ends = torch.cat([start, start + direction], 1)  # (B, 2S, 2)
    ahead = torch.cat([mask, mask], 1) & (ends[..., 0] > 0.0)  # the route known ahead:
    coverage = torch.where(ahead, ends.norm(dim=-1), torch.zeros_like(ends[..., 0])).amax(1)
    beyond = points.reshape(b, j * k, 2).norm(dim=-1) > coverage[:, None]  # the route's end
    worst[beyond.numpy()] = 0.0
    return torch.from_numpy(worst).reshape(b, j, k).amax(-1), mask.any(1)


def _past_open_end(along: np.ndarray, across: np.ndarray, length: np.ndarray,
                   other: np.ndarray, open_end: np.ndarray, margin_m: float) -> np.ndarray:
    """(B, P) bool: checkpoints in line with a lane (within ``margin_m`` across a segment
    it matches, ``along``, ``across``, not ``other`` (B, S, P)) past the end of a segment where
    its known pieces stop (``open_end`` (B, S), ``length`` (B, S)) — on the route, as far
    as the tokens tell. Traced on the freeway (seed 24, 290.5 s): every lane's pieces
    stopped at 42 m; straight on, the front bumper's checkpoint at 1.5 s lay 1.9 m past its
    lane's last end — within the coverage, set by a lane 16 m aside —, route keeping
    removed straight on and left only a steer into the next lane, behind a car 13 m/s
    slower; it hit it. Computed on the open ends only (a few per target)."""
    n = max(int(open_end.sum(1).max(initial=0)), 1)
    at = (np.arange(len(open_end))[:, None],
          np.argsort(~open_end, axis=1, kind="stable")[:, :n])  # the open ends first
    inside = ((along[at] > length[at][..., None]) & (np.abs(across[at]) <= margin_m)
              & ~other[at])
    return (inside & open_end[at][..., None]).any(1)


def off_route(ts: TokenSet, yaw_rates: np.ndarray, margin_m: float, heading_deg: float,
              horizon_s: float, tolerance_m: float, asked: np.ndarray | None = None
              ) -> torch.Tensor:
    """(B, J) bool: the yaw rates route keeping removes, never all of those ``asked`` (B, J)
    bool (None: all) — the least violation is the least among them, and a target with a
    route in its tokens has every yaw rate not asked removed; none of one without."""
    viol, has_route = route_violation(ts, yaw_rates, margin_m, heading_deg, horizon_s,
                                      asked=asked)
    best = viol.min(-1, keepdim=True).values
    allowed = viol <= torch.where(best > 0, best + tolerance_m, torch.zeros_like(best))
    return ~allowed & has_route[:, None]


BEND_WINDOW = 3  # vectors a bend's heading change is measured over (lanelet jitter)


def curve_speed(ts: TokenSet, lateral_accel: float, decel: float) -> np.ndarray:
    """The speed (B,) m/s from which each target can still slow, at ``decel`` m/s², to
    take the sharpest bend of its route ahead at ``lateral_accel`` m/s² (inf if none).

    A bend is the heading change from one vector of an on-route centre-line piece to the
    one BEND_WINDOW further (fewer in a shorter piece) over the length between their
    middles (κ, 1/m) — over one vector, the jitter of NGSIM's lanelets alone capped US-101
    cars at 10 m/s on a straight freeway (median; they drove 12). It counts where it lies
    in front of the target on a piece running within 90° of its heading; its limit
    √(lateral_accel / κ) is carried back over the distance d to it: √(v_c² + 2·decel·d).
    Without it a car meeting a 6 m right turn at 11 m/s needs a yaw rate beyond the 1.5
    rad/s the vocabulary has, and leaves its lane however the yaw rate is chosen."""
    # only the on-route centre-line pieces can hold a bend (a fifth of the pieces on the
    # capture of bench_cosim's city): each piece's limit from its own vectors, the same
    # values as over all pieces (measured there, 500 cars, one thread: 32.2 → 5.5 ms)
    pieces = (ts.map_on_route & (ts.map_type == MapType.LANE_CENTRE)
              & ts.vector_mask.any(-1))  # (B, M)
    half_len = half_length(ts)
    limit = np.full(pieces.shape, np.inf)
    limit[pieces] = _bend_limits(ts.map_vectors[pieces].astype(np.float64),
                                 ts.vector_mask[pieces], half_len[np.nonzero(pieces)[0]],
                                 lateral_accel, decel)
    return limit.min(-1, initial=np.inf)


def _bend_limits(vec: np.ndarray, valid: np.ndarray, half_len: np.ndarray,
                 lateral_accel: float, decel: float) -> np.ndarray:
    """:func:`curve_speed` of P on-route centre-line pieces, (P,) m/s: ``vec`` (P, V, 4)
    their vectors in the target's frame, ``valid`` (P, V) bool (a prefix), ``half_len``
    (P,) the target's half length, m."""
    dx, dy = vec[..., 2] - vec[..., 0], vec[..., 3] - vec[..., 1]
    theta, length = np.arctan2(dy, dx), np.hypot(dx, dy)
    n = valid.sum(-1, keepdims=True)  # (P, 1) valid vectors per piece
    k = np.clip(n - 1, 1, BEND_WINDOW)
    i = np.arange(vec.shape[1] - 1)[None]  # window starts
    j = np.minimum(i + k, vec.shape[1] - 1)
    pair = (i + k < n) & valid[..., :-1]
    bend = np.abs(np.remainder(np.take_along_axis(theta, j, -1) - theta[..., :-1] + np.pi,
                               2 * np.pi) - np.pi)
    run = np.cumsum(length, -1)  # arc length to each vector's end
    mid = run - 0.5 * length
    span = np.take_along_axis(mid, j, -1) - mid[..., :-1]
    kappa = bend / np.maximum(span, 1e-3)
    jx, jy = vec[..., :-1, 2], vec[..., :-1, 3]  # where the window starts to turn
    ahead = pair & (jx > 0.0) & (np.cos(theta[..., :-1]) > 0.0) & (kappa > 1e-4)
    dist = np.maximum(np.hypot(jx, jy) - half_len[:, None], 0.0)
    with np.errstate(divide="ignore"):
        limit = np.sqrt(lateral_accel / np.where(ahead, kappa, 0.0) + 2.0 * decel * dist)
    return np.where(ahead, limit, np.inf).min(-1, initial=np.inf)
