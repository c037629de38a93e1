"""Training shards: per agent, the 2 Hz sequence of token sets, action labels, previous actions.

One shard per source (``DIR/<split>/<name>.npz``). At every token time the world is the
one the tokens replay — labelled agents at their replayed states (within centimetres of
the log; what CTRA makes of the labels, as in closed loop), the others as logged — and
every labelled agent present gets a token set built by :func:`kigras_sumo.tokens.build_tokens`,
its label (the action it takes next) and its previous action (``START`` at a sequence's
first step). Coordinates are stored as float16 (≤ 0.03 m resolution within 64 m).
"""

from __future__ import annotations

import hashlib
import json
import zipfile
from dataclasses import asdict, dataclass, fields
from pathlib import Path

import numpy as np

from kigras_sumo.actions import ActionVocab
from kigras_sumo.atomic import atomic_write
from kigras_sumo.constants import DT_MODEL
from kigras_sumo.errors import DataError
from kigras_sumo.inverse import ActionLabels, InverseConfig, infer_actions
from kigras_sumo.tokens import StaticMap, TokenConfig, TokenSet, build_tokens, replayed_world
from kigras_sumo.types import Scene

SHARD_VERSION = 1
_HALF = ("agent_vectors", "agent_velocity", "map_vectors")


@dataclass(frozen=True)
class Shard:
    """S samples of one source in N sequences (one per labelled agent, steps in order).

    tokens: TokenSet with leading dimension S.  label, prev: (S,) int32 action tokens
    (prev = ``start_token`` at a sequence's first step).  seq_start: (N + 1,) int64.
    seq_agent: (N,) str.  seq_t0: (N,) float64 time (s) of each sequence's first step.
    """

    tokens: TokenSet
    label: np.ndarray
    prev: np.ndarray
    seq_start: np.ndarray
    seq_agent: np.ndarray
    seq_t0: np.ndarray
    start_token: int
    source: str
    site: str
    split: str

    @property
    def num_samples(self) -> int:
        return self.label.shape[0]

    def save(self, path: Path, key: str, stats: dict | None = None) -> None:
        """Write atomically; ``key`` (see :func:`shard_key`) and ``stats`` go in its meta."""
        arrays = {f"tok_{f.name}": getattr(self.tokens, f.name) for f in fields(TokenSet)}
        for name in _HALF:
            arrays[f"tok_{name}"] = arrays[f"tok_{name}"].astype(np.float16)
        meta = {"source": self.source, "site": self.site, "split": self.split,
                "start_token": self.start_token, "key": key, "version": SHARD_VERSION,
                "stats": stats or {}}
        with atomic_write(path) as f:
            np.savez_compressed(f, label=self.label, prev=self.prev, seq_start=self.seq_start,
                                seq_agent=self.seq_agent, seq_t0=self.seq_t0,
                                meta=np.array(json.dumps(meta)), **arrays)

    @staticmethod
    def load(path: Path) -> Shard:
        try:
            with np.load(path, allow_pickle=False) as z:
                meta = json.loads(str(z["meta"]))
                tok = TokenSet(**{f.name: z[f"tok_{f.name}"] for f in fields(TokenSet)})
                return Shard(tok, z["label"], z["prev"], z["seq_start"], z["seq_agent"],
                             z["seq_t0"], meta["start_token"], meta["source"], meta["site"],
                             meta["split"])
        except (OSError, KeyError, ValueError, zipfile.BadZipFile) as e:
            raise DataError(path, f"not a readable shard: {type(e).__name__}: {e}") from None


def shard_key(path: Path, *configs: object) -> str:
    """Cache key of a source file under given configs (name, size, mtime, versions)."""
    st = path.stat()
    text = json.dumps([str(path.resolve()), st.st_size, st.st_mtime_ns, SHARD_VERSION,
                       [asdict(c) for c in configs]], sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def read_meta(path: Path) -> dict | None:
    """The meta record of a shard file (key, stats, …), or None if there is no readable one."""
    try:
        with np.load(path, allow_pickle=False) as z:
            return json.loads(str(z["meta"]))
    except (OSError, KeyError, ValueError, zipfile.BadZipFile):
        return None


def shard_from_scene(scene: Scene, split: str, vocab: ActionVocab = ActionVocab(),
                     inverse: InverseConfig = InverseConfig(),
                     config: TokenConfig = TokenConfig()) -> tuple[Shard, ActionLabels]:
    """Label a scene and build the token set of every labelled agent at every token time."""
    labels = infer_actions(scene.agents, vocab, inverse)
    static = StaticMap.build(scene.roadmap, config)
    step = round(DT_MODEL / scene.agents.dt)
    t0k = np.where(labels.t0_index >= 0, labels.t0_index // step, -1)  # first token time
    num = (labels.tokens >= 0).sum(1)
    parts, who, when = [], [], []
    for j in range(int((t0k + num).max(initial=0))):
        targets = np.nonzero((t0k >= 0) & (t0k <= j) & (j < t0k + num))[0]
        if targets.size == 0:
            continue
        world = replayed_world(scene.agents, labels, j * step)
        parts.append(build_tokens(world, targets, static, scene.signals[:, j * step],
                                  scene.routes[targets], config))
        who.append(targets)
        when.append(np.full(targets.size, j))
    if not parts:
        raise DataError(scene.source, "no agent could be labelled (all tracks too short)")
    agent, j = np.concatenate(who), np.concatenate(when)
    order = np.lexsort((j, agent))  # sequences: by agent, then time
    agent, j = agent[order], j[order]
    tokens = TokenSet.concat(parts).rows(order)
    k = j - t0k[agent]
    label = labels.tokens[agent, k].astype(np.int32)
    start = len(vocab)
    prev = np.where(k > 0, labels.tokens[agent, np.maximum(k - 1, 0)], start).astype(np.int32)
    first = np.concatenate([[True], agent[1:] != agent[:-1]])
    seq_start = np.append(np.nonzero(first)[0], len(agent)).astype(np.int64)
    seq_agents = agent[first]
    shard = Shard(tokens, label, prev, seq_start, scene.agents.agent_id[seq_agents].astype(str),
                  scene.agents.t_start + t0k[seq_agents] * step * scene.agents.dt, start,
                  scene.source, scene.site, split)
    return shard, labels
