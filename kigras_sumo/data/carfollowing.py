"""NGSIM I-80 leader–follower pairs (``../shared/data/ngsim/i80_carfollowing``).

One parquet file, one row per 0.1 s of a pair: the follower's ``local_y`` (front bumper
along the road, m), ``v_vel`` (m/s), ``v_length`` and the leader's ``preceding_local_y``,
``preceding_vel``, ``preceding_length``. Pairs are split by a stable rule on their id
(every 5th pair in id order → validation), never by row. Rows are cleaned: a pair keeps
its longest run without a position jump (see :func:`_longest_consistent`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from kigras_sumo.errors import DataError
from kigras_sumo.types import AgentTracks, MapType, RoadMap, Scene

DEFAULT_PATH = Path("../shared/data/ngsim/i80_carfollowing/i80_carfollowing_pairs.parquet")
_COLUMNS = ("pair_id", "time", "local_y", "v_vel", "v_length", "v_width", "preceding_local_y",
            "preceding_vel", "preceding_length", "preceding_width")


@dataclass(frozen=True)
class FollowingPair:
    """One pair on a 0.1 s grid (T steps): follower and leader front-bumper positions along
    the lane (T,) m, speeds (T,) m/s, lengths and widths (m)."""

    pair_id: str
    follower_pos: np.ndarray
    follower_speed: np.ndarray
    leader_pos: np.ndarray
    leader_speed: np.ndarray
    follower_length: float
    follower_width: float
    leader_length: float
    leader_width: float
    dt: float = 0.1

    @property
    def num_steps(self) -> int:
        return len(self.follower_pos)

    def gap(self, follower_pos: np.ndarray | None = None) -> np.ndarray:
        """Bumper-to-bumper gap (T,) m of the logged (or given) follower positions."""
        f = self.follower_pos if follower_pos is None else follower_pos
        return self.leader_pos - self.leader_length - f


def read_pairs(path: Path = DEFAULT_PATH) -> list[FollowingPair]:
    """Every pair of the parquet file, in pair-id order."""
    path = Path(path)
    if not path.is_file():
        raise DataError(path, "no such file")
    try:
        import pyarrow.parquet as pq

        table = pq.read_table(path, columns=list(_COLUMNS))
    except ImportError:
        raise DataError(path, "reading parquet needs pyarrow (pip install 'pyarrow>=23,<24')"
                        ) from None
    except Exception as e:  # noqa: BLE001 - pyarrow raises many kinds
        raise DataError(path, f"not a car-following parquet file: {e}") from None
    col = {k: np.asarray(table.column(k)) for k in _COLUMNS}
    order = np.lexsort((col["time"], col["pair_id"]))
    col = {k: v[order] for k, v in col.items()}
    ids, first = np.unique(col["pair_id"], return_index=True)
    bounds = np.append(first, len(order))
    pairs = []
    for pid, lo, hi in zip(ids, bounds[:-1], bounds[1:], strict=True):
        c = {k: v[lo:hi] for k, v in col.items()}
        keep = _longest_consistent(c)
        if keep.stop - keep.start < MIN_STEPS:
            continue
        c = {k: v[keep] for k, v in c.items()}
        pairs.append(FollowingPair(
            str(pid), c["local_y"].astype(float), c["v_vel"].astype(float),
            c["preceding_local_y"].astype(float), c["preceding_vel"].astype(float),
            float(c["v_length"][0]), float(c["v_width"][0]), float(c["preceding_length"][0]),
            float(c["preceding_width"][0])))
    return pairs


MIN_STEPS = 100  # a pair shorter than 10 s after cleaning is dropped
JUMP = 5.0  # m/s: |Δposition / dt − speed| beyond this is a jump in the data


def _longest_consistent(c: dict[str, np.ndarray], dt: float = 0.1) -> slice:
    """The longest run of rows without a position jump of either vehicle (one pair of
    the file, 1175-1167, has its follower jump 60 m: two vehicles under one id)."""
    bad = np.zeros(len(c["time"]) - 1, bool)
    for pos, vel in (("local_y", "v_vel"), ("preceding_local_y", "preceding_vel")):
        bad |= np.abs(np.diff(c[pos]) / dt - c[vel][1:]) > JUMP
    bad |= ~np.isclose(np.diff(c["time"]), dt)
    cuts = np.concatenate([[0], np.nonzero(bad)[0] + 1, [len(c["time"])]])
    k = int(np.argmax(np.diff(cuts)))
    return slice(int(cuts[k]), int(cuts[k + 1]))


def split_pairs(pairs: list[FollowingPair]) -> tuple[list[FollowingPair], list[FollowingPair]]:
    """(train, validation): every 5th pair in id order is validation."""
    ordered = sorted(pairs, key=lambda p: p.pair_id)
    return ([p for i, p in enumerate(ordered) if i % 5 != 4],
            [p for i, p in enumerate(ordered) if i % 5 == 4])


LANE_WIDTH = 3.7


def pair_scene(pair: FollowingPair) -> Scene:
    """The pair as a Scene on a straight three-lane road along +x, both vehicles in the
    middle lane (y = 0): agent 0 the follower, agent 1 the leader, box centres."""
    t = pair.num_steps
    centre = np.stack([pair.follower_pos - 0.5 * pair.follower_length,
                       pair.leader_pos - 0.5 * pair.leader_length])  # (2, T)
    xy = np.stack([centre, np.zeros_like(centre)], -1)
    tracks = AgentTracks(np.array(["follower", "leader"]), xy, np.zeros((2, t)),
                         np.stack([pair.follower_speed, pair.leader_speed]),
                         np.array([pair.follower_length, pair.leader_length]),
                         np.array([pair.follower_width, pair.leader_width]),
                         np.zeros(2, np.int8), np.ones((2, t), bool), pair.dt)
    x0, x1 = float(centre.min()) - 100.0, float(centre.max()) + 100.0
    line = lambda y: np.array([[x0, y], [x1, y]])  # noqa: E731
    w = LANE_WIDTH
    polylines = [line(-w), line(0.0), line(w), line(-1.5 * w), line(-0.5 * w), line(0.5 * w),
                 line(1.5 * w)[::-1]]
    kinds = [MapType.LANE_CENTRE] * 3 + [MapType.ROAD_EDGE, MapType.LANE_BOUNDARY,
                                         MapType.LANE_BOUNDARY, MapType.ROAD_EDGE]
    roadmap = RoadMap.from_polylines(polylines, [int(k) for k in kinds],
                                     [0, 1, 2, -1, -1, -1, -1], ["right", "middle", "left"])
    return Scene(tracks, roadmap, np.zeros((3, t), np.int8), np.ones((2, 3), bool),
                 f"i80_pair_{pair.pair_id}", "i80cf")
