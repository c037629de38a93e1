"""The agent-centric token builder — the hinge of the project.

Training (from logged Scenes), the SUMO-free rollout and the live SUMO controller all call
:func:`build_tokens` on the same array types, so a model sees in deployment exactly what it
saw in training.

For B target agents at one instant, in each target's frame (origin at its box centre, x
along its heading):

- agents: the target itself (element 0) and its nearest K other valid agents within
  ``agent_radius``, each as the 4 edges of its box (x0, y0, x1, y1) plus its velocity;
- map: the nearest M map pieces within ``map_radius`` (by the distance to the piece's
  centre), each as up to V vectors between consecutive points, with its type, the signal
  state of its lane and whether its lane lies on the target's route.

Everything is vectorised over targets and elements; the static map geometry (pieces and
their grid index) is built once per network by :meth:`StaticMap.build`.

Defaults and their cost: K = 32 agents (128 box-edge vectors), M = 64 pieces of V = 8
vectors at ≤ 2.5 m (≤ 20 m each: a 50 m radius around a 5-lane freeway holds ~60 pieces),
i.e. 640 map vectors and 161 scene elements per target and step. The element count, not
the vector count, sets the cost of the fusion attention in the model.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

from kigras_sumo.constants import DT_MODEL
from kigras_sumo.geometry import box_corners
from kigras_sumo.inverse import ActionLabels
from kigras_sumo.roadmap import MapPieces, PieceIndex, cut_pieces
from kigras_sumo.types import AgentTracks, MapType, RoadMap, SignalState


@dataclass(frozen=True)
class TokenConfig:
    """Sizes and radii of a token set (see the module docstring for the cost)."""

    num_agents: int = 32
    num_pieces: int = 64
    piece_vectors: int = 8
    max_spacing: float = 2.5
    agent_radius: float = 50.0
    map_radius: float = 50.0

    def __post_init__(self) -> None:
        if min(self.num_agents, self.num_pieces, self.piece_vectors) < 1:
            raise ValueError("TokenConfig: counts must be ≥ 1")
        if min(self.max_spacing, self.agent_radius, self.map_radius) <= 0:
            raise ValueError("TokenConfig: spacing and radii must be > 0")


@dataclass(frozen=True)
class WorldState:
    """All A agents at one instant: xy (A, 2) centre m, yaw (A,) rad, speed (A,) m/s,
    length / width (A,) m, agent_type (A,) int8, valid (A,) bool."""

    xy: np.ndarray
    yaw: np.ndarray
    speed: np.ndarray
    length: np.ndarray
    width: np.ndarray
    agent_type: np.ndarray
    valid: np.ndarray

    @staticmethod
    def from_tracks(tracks: AgentTracks, step: int) -> WorldState:
        """The agents of ``tracks`` at ``step`` (unknown speeds count as 0)."""
        valid = tracks.valid[:, step]
        return WorldState(
            xy=np.where(valid[:, None], tracks.xy[:, step], 0.0),
            yaw=np.where(valid, tracks.yaw[:, step], 0.0),
            speed=np.where(valid, np.nan_to_num(tracks.speed[:, step]), 0.0),
            length=tracks.length, width=tracks.width, agent_type=tracks.agent_type,
            valid=valid)

    def with_states(self, rows: np.ndarray, states: np.ndarray) -> WorldState:
        """A copy with agents ``rows`` (n,) at ``states`` (n, 4) x, y, yaw, v and valid."""
        xy, yaw, speed = self.xy.copy(), self.yaw.copy(), self.speed.copy()
        valid = self.valid.copy()
        xy[rows], yaw[rows], speed[rows] = states[:, :2], states[:, 2], states[:, 3]
        valid[rows] = True
        return WorldState(xy, yaw, speed, self.length, self.width, self.agent_type, valid)


def replayed_world(tracks: AgentTracks, labels: ActionLabels, t: int) -> WorldState:
    """All agents at log step ``t`` (a token time) as their tokens replay them: labelled
    agents at their replayed states (what CTRA makes of the labels), the others as logged."""
    world = WorldState.from_tracks(tracks, t)
    step = round(DT_MODEL / tracks.dt)
    k = (t - labels.t0_index) // step  # (A,) token index of step t in each replay
    rows = np.nonzero((labels.t0_index >= 0) & (labels.t0_index <= t)
                      & (k < labels.replay.shape[1]))[0]
    rows = rows[np.isfinite(labels.replay[rows, k[rows], 0])]
    return world.with_states(rows, labels.replay[rows, k[rows]])


@dataclass(frozen=True)
class StaticMap:
    """The static map geometry of one network, built once: pieces and their index."""

    pieces: MapPieces
    index: PieceIndex
    num_lanes: int

    @staticmethod
    def build(roadmap: RoadMap, config: TokenConfig = TokenConfig()) -> StaticMap:
        pieces = cut_pieces(roadmap, config.piece_vectors, config.max_spacing)
        return StaticMap(pieces, PieceIndex.build(pieces, config.map_radius),
                         len(roadmap.lane_ids))


@dataclass(frozen=True)
class TokenSet:
    """Token inputs of B targets at one instant (Ka = 1 + K agents, M pieces, V vectors).

    Fields (float32 unless noted; coordinates in each target's frame):
        agent_vectors: (B, Ka, 4, 4) box edges (x0, y0, x1, y1), m; element 0 = the target.
        agent_velocity: (B, Ka, 2) m/s.   agent_type: (B, Ka) int8.
        agent_mask: (B, Ka) bool.         agent_index: (B, Ka) int32 world index, −1 pad.
        map_vectors: (B, M, V, 4) m.      vector_mask: (B, M, V) bool.
        map_type: (B, M) int8 MapType.    map_signal: (B, M) int8 SignalState.
        map_on_route: (B, M) bool.        map_mask: (B, M) bool.
        map_index: (B, M) int32 piece index, −1 pad.
    """

    agent_vectors: np.ndarray
    agent_velocity: np.ndarray
    agent_type: np.ndarray
    agent_mask: np.ndarray
    agent_index: np.ndarray
    map_vectors: np.ndarray
    vector_mask: np.ndarray
    map_type: np.ndarray
    map_signal: np.ndarray
    map_on_route: np.ndarray
    map_mask: np.ndarray
    map_index: np.ndarray

    def rows(self, index) -> TokenSet:
        """The token sets of the targets ``index`` (slice, ints or bool mask over B)."""
        return TokenSet(**{f.name: getattr(self, f.name)[index] for f in fields(self)})

    @staticmethod
    def concat(parts: list[TokenSet]) -> TokenSet:
        """The targets of ``parts``, one after the other (same slot counts)."""
        return TokenSet(**{f.name: np.concatenate([getattr(p, f.name) for p in parts])
                           for f in fields(TokenSet)})


def nearest(dist: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray]:
    """Column indices (B, k) of the k smallest finite entries of each row of dist (B, N),
    in increasing order, and their mask (B, k); padding columns are 0 with mask False."""
    b, n = dist.shape
    if n > k:
        part = np.argpartition(dist, k - 1, axis=1)[:, :k]
    else:
        part = np.broadcast_to(np.arange(n), (b, n))
    d = np.take_along_axis(dist, part, axis=1)
    order = np.argsort(d, axis=1, kind="stable")
    idx = np.take_along_axis(part, order, axis=1)
    mask = np.isfinite(np.take_along_axis(d, order, axis=1))
    if n < k:
        idx = np.pad(idx, [(0, 0), (0, k - n)])
        mask = np.pad(mask, [(0, 0), (0, k - n)])
    return np.where(mask, idx, 0), mask


def _to_frame(x: np.ndarray, y: np.ndarray, origin: np.ndarray, yaw: np.ndarray
              ) -> tuple[np.ndarray, np.ndarray]:
    """Coordinates x, y (B, ...) into the frames of B targets (origin (B, 2), yaw (B,))."""
    shape = (-1,) + (1,) * (x.ndim - 1)
    c, s = np.cos(yaw).reshape(shape), np.sin(yaw).reshape(shape)
    dx = x - origin[:, 0].reshape(shape)
    dy = y - origin[:, 1].reshape(shape)
    return c * dx + s * dy, c * dy - s * dx


def _vectors(x: np.ndarray, y: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """Vectors (..., n − 1, 4) = (x0, y0, x1, y1) float32 between consecutive points of
    x, y (..., n); zero where ``mask`` (..., n − 1) is False."""
    out = np.empty(x.shape[:-1] + (x.shape[-1] - 1, 4), np.float32)
    out[..., 0], out[..., 1] = x[..., :-1], y[..., :-1]
    out[..., 2], out[..., 3] = x[..., 1:], y[..., 1:]
    out *= mask[..., None]
    return out


def _select_agents(world: WorldState, targets: np.ndarray, cfg: TokenConfig
                   ) -> tuple[np.ndarray, np.ndarray]:
    """World indices (B, 1 + K) and mask: the target first, then its nearest neighbours."""
    dx = world.xy[targets, 0, None] - world.xy[None, :, 0]
    dy = world.xy[targets, 1, None] - world.xy[None, :, 1]
    d2 = dx * dx + dy * dy  # (B, A)
    d2 = np.where(world.valid[None] & (d2 <= cfg.agent_radius ** 2), d2, np.inf)
    d2[np.arange(len(targets)), targets] = np.inf
    idx, mask = nearest(d2, cfg.num_agents)
    return (np.concatenate([targets[:, None], idx], 1),
            np.concatenate([np.ones((len(targets), 1), bool), mask], 1))


def _agent_tokens(world: WorldState, targets: np.ndarray, cfg: TokenConfig) -> dict:
    return agent_tokens(world, targets, *_select_agents(world, targets, cfg))


def agent_tokens(world: WorldState, targets: np.ndarray, idx: np.ndarray, mask: np.ndarray
                 ) -> dict:
    """The :class:`TokenSet` agent fields (``agent_*``) of the agents ``idx`` (B, K) world
    indices (``mask`` (B, K) bool: which are real) in the frames of ``targets`` (B,) — the
    one encoding of boxes, for the tokens and for the guard's wider view
    (:mod:`kigras_sumo.far_view`)."""
    corners = box_corners(world.xy, world.yaw, world.length, world.width)  # (A, 4, 2)
    ring = np.concatenate([corners, corners[:, :1]], axis=1)  # (A, 5, 2): closed outline
    x, y = _to_frame(ring[idx, :, 0], ring[idx, :, 1], world.xy[targets], world.yaw[targets])
    rel = world.yaw[idx] - world.yaw[targets][:, None]
    speed = np.where(mask, world.speed[idx], 0.0)
    vel = np.stack([speed * np.cos(rel), speed * np.sin(rel)], -1).astype(np.float32)
    edge_mask = np.broadcast_to(mask[..., None], x.shape[:2] + (4,))
    return dict(agent_vectors=_vectors(x, y, edge_mask), agent_velocity=vel,
                agent_type=np.where(mask, world.agent_type[idx], 0).astype(np.int8),
                agent_mask=mask, agent_index=np.where(mask, idx, -1).astype(np.int32))


def _map_tokens(static: StaticMap, origin: np.ndarray, yaw: np.ndarray, signals: np.ndarray,
                on_route: np.ndarray | None, cfg: TokenConfig) -> dict:
    p = static.pieces
    cand = static.index.candidates(origin)  # (B, C)
    safe = np.maximum(cand, 0)
    dx = p.centre[safe, 0] - origin[:, 0, None]
    dy = p.centre[safe, 1] - origin[:, 1, None]
    d2 = dx * dx + dy * dy
    reach = cfg.map_radius + p.radius[safe]
    d2 = np.where((cand >= 0) & (d2 <= reach * reach), d2, np.inf)
    col, mask = nearest(d2, cfg.num_pieces)
    ids = np.take_along_axis(safe, col, axis=1)  # (B, M)
    x, y = _to_frame(p.x[ids], p.y[ids], origin, yaw)  # (B, M, V+1)
    vmask = p.valid[ids][:, :, 1:] & mask[..., None]
    lane, kind = p.lane[ids], p.kind[ids]
    has_lane = lane >= 0
    signal_kind = (kind == MapType.LANE_CENTRE) | (kind == MapType.STOP_LINE)
    signal = np.where(has_lane & signal_kind & mask, signals[np.maximum(lane, 0)],
                      SignalState.NONE)
    route = np.zeros_like(mask)
    if on_route is not None:
        rows = np.arange(len(origin))[:, None]
        route = on_route[rows, np.maximum(lane, 0)] & has_lane & (kind == MapType.LANE_CENTRE)
    return dict(map_vectors=_vectors(x, y, vmask), vector_mask=vmask,
                map_type=np.where(mask, kind, 0).astype(np.int8),
                map_signal=signal.astype(np.int8), map_on_route=route & mask, map_mask=mask,
                map_index=np.where(mask, ids, -1).astype(np.int32))


def build_tokens(world: WorldState, targets: np.ndarray, static: StaticMap,
                 signals: np.ndarray, on_route: np.ndarray | None = None,
                 config: TokenConfig = TokenConfig()) -> TokenSet:
    """Token sets of ``targets`` (B,) int, world indices of valid agents.

    Args:
        world: all agents now.  static: the network's pieces and index (same config).
        signals: (L,) int8 SignalState of every lane now.
        on_route: (B, L) bool, lanes on each target's route (None: no route known).
    """
    targets = np.asarray(targets, dtype=np.int64)
    if not world.valid[targets].all():
        raise ValueError("build_tokens: every target must be a valid agent")
    origin, yaw = world.xy[targets], world.yaw[targets]
    return TokenSet(**_agent_tokens(world, targets, config),
                    **_map_tokens(static, origin, yaw, signals, on_route, config))
