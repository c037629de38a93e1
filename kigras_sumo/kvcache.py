"""Incremental decoding: a per-agent cache of the temporal layers' keys and values.

Each agent (a row of the cache) keeps the keys and values of its last W steps (W = the
trained sequence length) in a ring; a new step attends to them and overwrites the oldest.
Keys carry rotary positions of their absolute step, so attention depends on step
differences only and the sliding window needs no recomputation: a vehicle can drive for
an hour at a constant cost per decision. ``step`` gives the logits a full causal decode of
the last W steps would give (tests check 1e-5).
"""

from __future__ import annotations

import torch
import torch.nn.functional as F

from kigras_sumo.model import KigrasModel, rope


class TemporalCache:
    """Keys / values (layers, capacity, heads, W, dh) for up to ``capacity`` agents: each
    layer's rows contiguous, so a step gathers its agents with ``index_select`` (405 of
    1,024 agents, one layer's keys: 0.09 ms, against 0.73 for ``k[rows, layer]``)."""

    def __init__(self, model: KigrasModel, capacity: int, window: int | None = None,
                 device: torch.device | str = "cpu", dtype: torch.dtype = torch.float32) -> None:
        cfg = model.cfg
        self.window = window or cfg.max_steps
        shape = (len(model.temporal), capacity, cfg.heads, self.window, cfg.d_model // cfg.heads)
        self.k = torch.zeros(shape, device=device, dtype=dtype)
        self.v = torch.zeros(shape, device=device, dtype=dtype)
        self.filled = torch.zeros(capacity, dtype=torch.long, device=device)
        self.pos = torch.zeros(capacity, dtype=torch.long, device=device)

    @property
    def capacity(self) -> int:
        return self.k.shape[1]

    def reset(self, rows: torch.Tensor) -> None:
        """Forget the history of agents ``rows`` (a new vehicle takes the slot)."""
        self.filled[rows] = 0
        self.pos[rows] = 0

    @torch.inference_mode()
    def step(self, model: KigrasModel, h: torch.Tensor, rows: torch.Tensor) -> torch.Tensor:
        """Logits (N, A) of the next step of agents ``rows`` (N,) from scene tokens h (N, d)."""
        pos = self.pos[rows]
        slot = pos % self.window
        valid = torch.arange(self.window, device=h.device)[None] < (self.filled[rows] + 1)[:, None]
        x = h[:, None]  # (N, 1, d)
        for layer, blk in enumerate(model.temporal):
            q, k, v = blk.split(x)  # (N, heads, 1, dh)
            q, k = rope(q, pos[:, None]), rope(k, pos[:, None])
            keys, values = self.k[layer], self.v[layer]  # (capacity, heads, W, dh) views
            keys[rows, :, slot] = k[:, :, 0]
            values[rows, :, slot] = v[:, :, 0]
            attn = F.scaled_dot_product_attention(q, keys.index_select(0, rows),
                                                  values.index_select(0, rows),
                                                  attn_mask=valid[:, None, None, :])
            x = blk.finish(x, attn)
        self.filled[rows] = torch.clamp(self.filled[rows] + 1, max=self.window)
        self.pos[rows] = pos + 1
        return model.head(model.norm(x[:, 0]))
