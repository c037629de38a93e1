"""Shards → training batches: sequences cut into windows of ≤ W steps, collated as StepBatch.

All shards of a split are held in memory (float16 coordinates as stored); a batch gathers
(B, W) samples and converts them to torch tensors. The previous action of a window's first
step is the real one (``START`` only at a sequence's true start).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from kigras_sumo.data.files import find_files
from kigras_sumo.data.shards import Shard
from kigras_sumo.errors import DataError
from kigras_sumo.model import StepBatch
from kigras_sumo.tokens import TokenSet


@dataclass(frozen=True)
class ShardSet:
    """S samples of N sequences from many shards: tokens (S, …), label / prev (S,),
    seq_start (N + 1,), seq_site (N,) str."""

    tokens: TokenSet
    label: np.ndarray
    prev: np.ndarray
    seq_start: np.ndarray
    seq_site: np.ndarray

    @property
    def num_samples(self) -> int:
        return self.label.shape[0]

    @staticmethod
    def load(paths: list[Path], split: str) -> ShardSet:
        """Every shard of ``split`` under ``paths`` (shard files or tokenize output dirs)."""
        files = [f for f in find_files(paths, (".npz",)) if f.parent.name == split]
        if not files:
            raise DataError(", ".join(map(str, paths)), f"no {split} shards found")
        shards = [Shard.load(f) for f in files]
        offset = np.cumsum([0] + [s.num_samples for s in shards])
        starts = [s.seq_start[:-1] + o for s, o in zip(shards, offset, strict=False)]
        tokens = TokenSet.concat([s.tokens for s in shards])
        return ShardSet(tokens, np.concatenate([s.label for s in shards]),
                        np.concatenate([s.prev for s in shards]),
                        np.append(np.concatenate(starts), offset[-1]),
                        np.concatenate([[s.site] * (len(s.seq_start) - 1) for s in shards]))

    def windows(self, max_steps: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Every sequence cut into consecutive windows of ≤ max_steps: their first sample
        (n,), length (n,) and sequence index (n,)."""
        length = np.diff(self.seq_start)
        count = -(-length // max_steps)
        seq = np.repeat(np.arange(len(length)), count)
        k = np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count)
        first = self.seq_start[seq] + k * max_steps
        return first, np.minimum(max_steps, self.seq_start[seq + 1] - first), seq

    def batch(self, first: np.ndarray, length: np.ndarray, max_steps: int
              ) -> tuple[StepBatch, torch.Tensor]:
        """StepBatch of B windows (first, length (B,)) padded to T = max(length), and the
        targets (B, T) (−1 on padding)."""
        t = int(length.max())
        steps = np.arange(t)[None]
        mask = steps < length[:, None]
        idx = np.where(mask, first[:, None] + steps, first[:, None])  # (B, T)
        tok = self.tokens

        def f(x: np.ndarray, dtype: torch.dtype) -> torch.Tensor:
            return torch.from_numpy(np.ascontiguousarray(x[idx])).to(dtype)

        batch = StepBatch(
            agent_vectors=f(tok.agent_vectors, torch.float32),
            agent_velocity=f(tok.agent_velocity, torch.float32),
            agent_type=f(tok.agent_type, torch.long), agent_mask=f(tok.agent_mask, torch.bool),
            map_vectors=f(tok.map_vectors, torch.float32),
            vector_mask=f(tok.vector_mask, torch.bool),
            map_type=f(tok.map_type, torch.long), map_signal=f(tok.map_signal, torch.long),
            map_on_route=f(tok.map_on_route, torch.bool), map_mask=f(tok.map_mask, torch.bool),
            prev=f(self.prev, torch.long), step_mask=torch.from_numpy(mask))
        targets = torch.from_numpy(np.where(mask, self.label[idx], -1)).long()
        return batch, targets
