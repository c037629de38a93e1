"""What is ahead of each target in its token set, and Krauss's safe speed behind it, a red
light ahead, traffic near: the guard's longitudinal half (:mod:`kigras_sumo.guard`) reads
them."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from kigras_sumo.constants import DT_MODEL
from kigras_sumo.side_guard import box_shapes
from kigras_sumo.tokens import TokenSet
from kigras_sumo.types import SignalState

if TYPE_CHECKING:
    from kigras_sumo.guard import GuardConfig

LEADER_CIRCLES = 5  # circles per box in the leader's corridor test (a truck: 4.8 widths)


def leader_ahead(ts: TokenSet, corridor_m: float, cfg: GuardConfig | None = None,
                 shapes: tuple[np.ndarray, ...] | None = None) -> tuple[np.ndarray, np.ndarray]:
    """For each of the B targets: the gap (m) from its front to the box ahead in its
    corridor that it must keep the lowest speed behind (with ``cfg``: Krauss's safe speed,
    :func:`_most_constraining`; without: the nearest) (inf if none; 0 if one already
    overlaps it) and that box's speed along the target's heading (m/s, ≥ 0). Both (B,)
    float64.

    Each box is LEADER_CIRCLES circles along its length (radius half its width); a circle
    reaching into the corridor (the target's half-width + ``corridor_m`` either side of its
    heading) ahead of the target's centre puts its box in the way, if the box's centre is
    ahead of the target's. (Boxes' axis-aligned
    extents overstate an angled box: a 12 m truck at 5° in the next lane reached into the
    corridor and held the car beside it — measured at the freeway's merge, where cars
    stood "behind" the ones beside them and the jam began.)

    With ``cfg``, a box of the same direction that is moving into the corridor counts
    already (:func:`_cutting_in`, ``cut_in_s``), and a box heading more than
    ``same_direction_deg`` away from the target (crossing, turning, oncoming: at a
    junction the straight corridor meets them all) counts only when it is imminent,
    within speed · ``imminent_s`` + 5 m. ``shapes``:
    :func:`~kigras_sumo.side_guard.box_shapes` of ``ts`` if already computed."""
    ego = ts.agent_vectors[:, 0, :, :2]  # (B, 4, 2) corners, axis-aligned in its frame
    half_len = np.abs(ego[..., 0]).max(-1)[:, None]
    half_wid = (np.abs(ego[..., 1]).max(-1) + corridor_m)[:, None, None]
    centre, heading, length, width = (a[:, 1:] for a in shapes or box_shapes(ts))
    along = np.linspace(-1.0, 1.0, LEADER_CIRCLES) * np.maximum(
        0.5 * (length - width), 0.0)[..., None]  # (B, K, C) offsets along each box
    cx = centre[..., 0, None] + along * np.cos(heading)[..., None]
    cy = centre[..., 1, None] + along * np.sin(heading)[..., None]
    r = 0.5 * width[..., None]
    hit = (np.abs(cy) < half_wid + r) & (cx + r > 0.0)  # (B, K, C)
    if cfg is not None and cfg.cut_in_s > 0:
        hit |= _cutting_in(ts, cy, half_wid + r, heading, cfg) & (cx + r > 0.0)
    # a box whose centre is behind ours is no leader, even with its nose in our corridor:
    # two cars side by side, each angled towards the other, otherwise each wait for the
    # other for ever (measured on the freeway: queues of such pairs standing 90–114 s)
    hit &= (centre[..., 0] > 0.0)[..., None]
    gap = np.where(hit, np.maximum(cx - r - half_len[..., None], 0.0), np.inf).min(-1)
    ahead = ts.agent_mask[:, 1:] & np.isfinite(gap)
    if cfg is not None:
        v = np.maximum(ts.agent_velocity[:, 0, 0].astype(np.float64), 0.0)
        near = gap <= (v * cfg.imminent_s + 5.0)[:, None]
        ahead &= (np.cos(heading) >= np.cos(np.radians(cfg.same_direction_deg))) | near
    gap = np.where(ahead, gap, np.inf)
    speeds = np.maximum(ts.agent_velocity[:, 1:, 0].astype(np.float64), 0.0)  # (B, K)
    k = gap.argmin(-1) if cfg is None else _most_constraining(gap, speeds, cfg)
    rows = np.arange(len(k))
    return gap[rows, k], np.where(np.isfinite(gap[rows, k]), speeds[rows, k], 0.0)


def _most_constraining(gap: np.ndarray, speeds: np.ndarray, cfg: GuardConfig) -> np.ndarray:
    """(B,) index of the box with the lowest safe speed behind it among gaps (B, K) m at
    speeds (B, K) m/s (the first among equals: the guard reads only the safe speed of the
    pair returned). The nearest alone let a nearer, faster box
    hide a standing one: a car passing in the next lane, reaching into the corridor (or
    cutting in), 0 m ahead at 5.6 m/s, stood for the standing car 1.3 m beyond it, and the
    restart rule then made the car behind go into that one (traced on a random
    ``netgenerate`` network, thirtieth session)."""
    return safe_speed(gap, speeds, cfg).argmin(-1)


def _cutting_in(ts: TokenSet, cy: np.ndarray, reach: np.ndarray, heading: np.ndarray,
                cfg: GuardConfig) -> np.ndarray:
    """(B, K, C) bool: circles (lateral places ``cy`` (B, K, C), m) of boxes going the
    target's way that their sideways motion brings within ``reach`` of its axis at 0.5 s
    steps up to ``cfg.cut_in_s`` — a car changing into the target's lane is its leader
    before it gets there, at today's gap. Measured on the freeway (30 min, seed 3): two
    of five collisions were learned cars running into a learned car that had cut in
    2.5–7 m ahead; the corridor saw it only once it was in, too late to brake."""
    vy = ts.agent_velocity[:, 1:, 1].astype(np.float64)[..., None]  # (B, K, 1) m/s
    same = (np.cos(heading) >= np.cos(np.radians(cfg.same_direction_deg)))[..., None]
    steps = np.arange(DT_MODEL, cfg.cut_in_s + 1e-9, DT_MODEL)
    into = np.zeros(cy.shape, bool)
    for t in steps:
        into |= np.abs(cy + vy * t) < reach
    return into & same


def safe_speed(gap: np.ndarray, v_lead: np.ndarray, cfg: GuardConfig) -> np.ndarray:
    """Krauss's safe speed (B,) m/s for gaps (B,) m and leader speeds (B,) m/s."""
    g = np.maximum(gap - cfg.min_gap, 0.0)
    bt = cfg.decel * cfg.reaction_s
    with np.errstate(invalid="ignore"):
        v = -bt + np.sqrt(bt * bt + v_lead ** 2 + 2.0 * cfg.decel * g)
    return np.where(np.isfinite(gap), v, np.inf)


def red_ahead(ts: TokenSet, reach_m: float = 30.0) -> np.ndarray:
    """(B,) bool: a lane of the target's route within ``reach_m`` ahead shows red or
    yellow in its tokens — a car standing there waits, it is not stuck (in SUMO the stop
    line is a leader as well; NGSIM rollouts know only the tokens)."""
    stop = np.isin(ts.map_signal, (SignalState.RED, SignalState.YELLOW)) & ts.map_on_route
    x, y = ts.map_vectors[..., 2], ts.map_vectors[..., 3]  # (B, M, V) vector ends
    near = ts.vector_mask & (x > -5.0) & (np.hypot(x, y) < reach_m)
    return (stop & near.any(-1)).any(-1)


def traffic_near(ts: TokenSet, cfg: GuardConfig, reach_m: float = 30.0,
                 shapes: tuple[np.ndarray, ...] | None = None) -> np.ndarray:
    """(B,) bool: traffic that makes pulling away unwise — a box heading more than
    ``same_direction_deg`` away from the target's heading (crossing, turning, oncoming)
    with its centre ahead of the target's rear and within ``reach_m``, or one beside
    (centre within 4.5 m sideways, 6 m behind to 15 m ahead) closing in sideways faster
    than 0.3 m/s. Measured: a learned left turner pulled away into the oncoming car it was
    waiting for; queued cars pulled away into neighbours changing into their lane.
    ``shapes``: :func:`~kigras_sumo.side_guard.box_shapes` of ``ts`` if already computed."""
    centre, heading, _, _ = (a[:, 1:] for a in shapes or box_shapes(ts))  # (B, K, 2), (B, K)
    x, y = centre[..., 0], centre[..., 1]
    other = np.cos(heading) < np.cos(np.radians(cfg.same_direction_deg))
    crossing = other & (np.hypot(x, y) < reach_m) & (x > -2.5)
    vy = ts.agent_velocity[:, 1:, 1].astype(np.float64)
    closing = (np.abs(y) < 4.5) & (x > -6.0) & (x < 15.0) & (y * vy < -0.3 * np.abs(y))
    return (ts.agent_mask[:, 1:] & (crossing | closing)).any(-1)
