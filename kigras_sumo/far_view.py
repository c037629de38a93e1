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
SAME_WAY_DEG of its heading, ahead of it or, behind it, faster than it, that are not
among its tokens — encoded by the tokens' own :func:`~kigras_sumo.tokens.agent_tokens`,
so every rule reads them like any other box: the safe speed behind one angled into the
corridor, the gap acceptance of a lane change ahead and behind.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from kigras_sumo.tokens import TokenSet, WorldState, agent_tokens, nearest

FAR_RADIUS_M = 120.0  # 20 m/s slower needs 67 m at B_SAFE; 25 m/s slower, 104 m
FAR_COUNT = 6  # boxes added per target at most
FAR_BAND_M = 8.0  # sideways, in the target's frame: its lane and the next on each side
SAME_WAY_DEG = 45.0  # heading within this of the target's (not oncoming, not crossing)


def far_boxes(world: WorldState, targets: np.ndarray, token_index: np.ndarray,
              radius_m: float = FAR_RADIUS_M, count: int = FAR_COUNT,
              band_m: float = FAR_BAND_M) -> tuple[np.ndarray, np.ndarray]:
    """World indices (B, count) and mask (B, count) bool of the boxes near each of
    ``targets`` (B,) world indices that its tokens lack (``token_index`` (B, Ka) int, the
    token set's ``agent_index``, −1 padding): valid, centre within ``radius_m`` of the
    target's and at most ``band_m`` sideways, heading within SAME_WAY_DEG of its heading,
    ahead of its centre or behind it and faster along its heading — the nearest
    ``count`` of them by how far ahead or behind."""
    origin, yaw = world.xy[targets], world.yaw[targets]
    c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
    dx = world.xy[None, :, 0] - origin[:, 0, None]  # (B, A)
    dy = world.xy[None, :, 1] - origin[:, 1, None]
    ahead, aside = c * dx + s * dy, c * dy - s * dx
    cos_rel = np.cos(world.yaw[None] - yaw[:, None])
    closing = (ahead > 0.0) | (world.speed[None] * cos_rel > world.speed[targets][:, None])
    keep = (world.valid[None] & (cos_rel >= np.cos(np.radians(SAME_WAY_DEG))) & closing
            & (np.abs(aside) <= band_m) & (dx * dx + dy * dy <= radius_m * radius_m))
    rows = np.repeat(np.arange(len(targets)), token_index.shape[1])
    cols = token_index.reshape(-1)
    keep[rows[cols >= 0], cols[cols >= 0]] = False  # in the tokens (the target: slot 0)
    return nearest(np.where(keep, np.abs(ahead), np.inf), count)


def with_far(ts: TokenSet, world: WorldState, targets: np.ndarray, **options) -> TokenSet:
    """``ts`` (the token sets of ``targets`` (B,)) with :func:`far_boxes`' boxes (its
    ``options``) appended to the agent slots — (B, Ka + count) — encoded like the tokens'
    own. The map fields are the same arrays."""
    idx, mask = far_boxes(world, targets, ts.agent_index, **options)
    far = agent_tokens(world, np.asarray(targets, dtype=np.int64), idx, mask)
    return replace(ts, **{k: np.concatenate([getattr(ts, k), v], 1) for k, v in far.items()})
