"""The guard's wider view: the boxes ahead, and the faster ones behind, beyond the tokens.

The model sees its 32 nearest boxes within 50 m (:mod:`kigras_sumo.tokens`). At freeway
speed that is too short to judge a lane change by: to follow a car 20 m/s slower braking
at most B_SAFE (3 m/s², :mod:`kigras_sumo.side_guard`) takes a gap of 67 m, and a car
closing that fast is 50 m away 2.5 s before it arrives. Traced on the freeway: a learned
car at 32.5 m/s moved into the lane of a car at 11.5 m/s 55 m ahead — outside its tokens,
and not SUMO's lane leader of a car whose front bumper was still in the next lane — and
hit it 3 s later, braking hard from the moment its tokens showed it (seed 22, 643.8 s);
a learned car at 12.7 m/s changed into the lane of one coming at 33.3 m/s from 50–60 m
behind (seed 23, 2,775.8 s); one at 27.6 m/s changed in 43 m behind a car at 14.4 (seed
24, 292.0 s).

So the guard, not the model (its tokens stay as in training), reads a wider set: the
token set's boxes and up to FAR_COUNT more — the nearest (by how far ahead or behind)
within FAR_RADIUS_M of the target, at most FAR_BAND_M sideways, heading within
SAME_WAY_DEG of its heading, ahead of it and FAR_DV slower or behind it and FAR_DV
faster, that are not among its tokens — encoded by the tokens' own
:func:`~kigras_sumo.tokens.agent_tokens`, so every rule reads them like any other box:
the safe speed behind one angled into the corridor, the gap acceptance of a lane change
ahead and behind.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from kigras_sumo.tokens import TokenSet, WorldState, agent_tokens

FAR_RADIUS_M = 120.0  # 20 m/s slower needs 67 m at B_SAFE; 25 m/s slower, 104 m
FAR_COUNT = 6  # boxes added per target at most
FAR_BAND_M = 8.0  # sideways, in the target's frame: its lane and the next on each side
SAME_WAY_DEG = 45.0  # heading within this of the target's (not oncoming, not crossing)
FAR_DV = 10.0  # m/s slower ahead or faster behind at least: closer speeds need no more room
# than the tokens hold (following 10 m/s slower at B_SAFE takes 17 m; 16 m/s, the tokens' 45)


def far_boxes(world: WorldState, targets: np.ndarray, token_index: np.ndarray,
              radius_m: float = FAR_RADIUS_M, count: int = FAR_COUNT,
              band_m: float = FAR_BAND_M) -> tuple[np.ndarray, np.ndarray]:
    """World indices (B, count) and mask (B, count) bool of the boxes near each of
    ``targets`` (B,) world indices that its tokens lack (``token_index`` (B, Ka) int, the
    token set's ``agent_index``, −1 padding): valid, centre within ``radius_m`` of the
    target's and at most ``band_m`` sideways, heading within SAME_WAY_DEG of its heading,
    ahead of its centre and FAR_DV slower along its heading, or behind it and FAR_DV
    faster — the nearest ``count`` of them by how far ahead or behind (padding: index 0,
    mask False). Only the pairs within ``radius_m`` are computed with (measured on 473
    targets among 1,400 agents, one thread: 38 ms over every pair)."""
    targets = np.asarray(targets, dtype=np.int64)
    xy = world.xy.astype(np.float32)
    dx = xy[None, :, 0] - xy[targets, 0, None]  # (B, A)
    dy = xy[None, :, 1] - xy[targets, 1, None]
    near = (dx * dx + dy * dy <= radius_m * radius_m) & world.valid[None]
    rows = np.repeat(np.arange(len(targets)), token_index.shape[1])
    cols = token_index.reshape(-1)
    near[rows[cols >= 0], cols[cols >= 0]] = False  # in the tokens (the target: slot 0)
    b, a = np.nonzero(near)  # the pairs within reach
    yaw = world.yaw[targets][b]
    c, s = np.cos(yaw), np.sin(yaw)
    ahead = c * dx[b, a] + s * dy[b, a]
    aside = c * dy[b, a] - s * dx[b, a]
    cos_rel = np.cos(world.yaw[a] - yaw)
    dv = world.speed[a] * cos_rel - world.speed[targets][b]  # m/s along the target's heading
    keep = ((cos_rel >= np.cos(np.radians(SAME_WAY_DEG))) & (np.abs(aside) <= band_m)
            & np.where(ahead > 0.0, dv <= -FAR_DV, dv >= FAR_DV))
    return _nearest_per_row(b[keep], a[keep], np.abs(ahead[keep]), len(targets), count)


def _nearest_per_row(rows: np.ndarray, cols: np.ndarray, dist: np.ndarray, n_rows: int,
                     count: int) -> tuple[np.ndarray, np.ndarray]:
    """(n_rows, count) of ``cols`` and a mask: each row's ``count`` pairs (``rows``,
    ``cols``, ``dist`` (P,) each) of the smallest ``dist``, nearest first."""
    order = np.lexsort((dist, rows))
    rows, cols = rows[order], cols[order]
    rank = np.arange(len(rows)) - np.searchsorted(rows, rows)  # place within its row
    take = rank < count
    idx, mask = np.zeros((n_rows, count), np.int64), np.zeros((n_rows, count), bool)
    idx[rows[take], rank[take]], mask[rows[take], rank[take]] = cols[take], True
    return idx, mask


def with_far(ts: TokenSet, world: WorldState, targets: np.ndarray, **options) -> TokenSet:
    """``ts`` (the token sets of ``targets`` (B,)) with :func:`far_boxes`' boxes (its
    ``options``) appended to the agent slots — (B, Ka + count) — encoded like the tokens'
    own. The map fields are the same arrays."""
    idx, mask = far_boxes(world, targets, ts.agent_index, **options)
    far = agent_tokens(world, np.asarray(targets, dtype=np.int64), idx, mask)
    return replace(ts, **{k: np.concatenate([getattr(ts, k), v], 1) for k, v in far.items()})
