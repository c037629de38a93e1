"""The KiGRAS network: scene fusion per step, causal decoding over steps, 3,969 actions.

Per step of an agent's sequence (one :class:`~kigras_sumo.tokens.TokenSet` row):

1. **Spatial encoder** — every vector (x0, y0, x1, y1, and its direction and length) goes
   through one MLP shared by agent box edges and map vectors (the *unified spatial
   representation*; ``unified=False`` gives agents and map their own MLPs), max-pooled
   over the vectors of each element → one 64-d embedding per agent / map piece.
2. **Attribute encoders** add agent type, ego flag and velocity, or map type, signal
   state and (``route=True``) the on-route flag.
3. **Fusion** — a step token, carrying the embedding of the previous action
   (*U-embedding*; ``u_embedding=False`` leaves it out), attends with the elements through
   3 self-attention layers; its output is the step's scene token.
4. **Temporal decoder** — 3 causal self-attention layers over the step tokens of the
   sequence (``temporal=False``: each step on its own), then a linear head → logits over
   the action vocabulary.

``forward(batch, targets)`` returns ``(logits, loss)`` like nanoGPT; :meth:`KigrasModel.log_prob`
scores given action sequences (for DPO); :meth:`KigrasModel.step` decodes one new step per
sequence with a KV cache (see :mod:`kigras_sumo.kvcache`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict, dataclass

import torch
import torch.nn.functional as F
from torch import nn

from kigras_sumo.parallel import row_blocks, thread_map
from kigras_sumo.types import AgentType, MapType, SignalState


@dataclass(frozen=True)
class ModelConfig:
    """Sizes and switches of the network (the paper's defaults)."""

    d_model: int = 64
    heads: int = 4
    ff_mult: int = 2
    fusion_layers: int = 3
    temporal_layers: int = 3
    max_steps: int = 18  # trained sequence length = KV-cache window: 9 s at 2 Hz
    num_actions: int = 3969
    dropout: float = 0.0  # CPU-bound: the masks cost ~10 % of a step; 750k samples
    unified: bool = True
    u_embedding: bool = True
    temporal: bool = True
    route: bool = True

    def __post_init__(self) -> None:
        if self.d_model % self.heads:
            raise ValueError("ModelConfig: d_model must be a multiple of heads")

    @property
    def start_token(self) -> int:
        """Previous-action id of a sequence's first step."""
        return self.num_actions

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class StepBatch:
    """Model inputs for B sequences × T steps (torch tensors; shapes as in TokenSet with
    leading (B, T)). prev: (B, T) long previous actions; step_mask: (B, T) bool."""

    agent_vectors: torch.Tensor  # (B, T, Ka, 4, 4)
    agent_velocity: torch.Tensor  # (B, T, Ka, 2)
    agent_type: torch.Tensor  # (B, T, Ka) long
    agent_mask: torch.Tensor  # (B, T, Ka) bool
    map_vectors: torch.Tensor  # (B, T, M, V, 4)
    vector_mask: torch.Tensor  # (B, T, M, V) bool
    map_type: torch.Tensor  # (B, T, M) long
    map_signal: torch.Tensor  # (B, T, M) long
    map_on_route: torch.Tensor  # (B, T, M) bool
    map_mask: torch.Tensor  # (B, T, M) bool
    prev: torch.Tensor  # (B, T) long
    step_mask: torch.Tensor  # (B, T) bool

    def to(self, device: torch.device | str) -> StepBatch:
        return StepBatch(**{k: v.to(device, non_blocking=True) for k, v in self.__dict__.items()})

    @property
    def shape(self) -> tuple[int, int]:
        return tuple(self.prev.shape)

    def trimmed(self) -> StepBatch:
        """The same batch without the trailing agent and map slots that no sequence uses
        (padding: masked keys change nothing, so the scene tokens are the same). In SUMO
        most of the 32 agent slots are empty — 12 % filled on the benchmark's city —, and
        attention costs the square of the slots."""
        ka = _used(self.agent_mask)
        m = _used(self.map_mask)
        return StepBatch(self.agent_vectors[:, :, :ka], self.agent_velocity[:, :, :ka],
                         self.agent_type[:, :, :ka], self.agent_mask[:, :, :ka],
                         self.map_vectors[:, :, :m], self.vector_mask[:, :, :m],
                         self.map_type[:, :, :m], self.map_signal[:, :, :m],
                         self.map_on_route[:, :, :m], self.map_mask[:, :, :m], self.prev,
                         self.step_mask)


def _used(mask: torch.Tensor) -> int:
    """1 + the last slot (last axis of ``mask`` (B, T, K)) valid anywhere; at least 1."""
    return max(int(_width(mask).max()), 1) if mask.numel() else 1


def chunks_in_order(b: StepBatch, order: torch.Tensor, size: int
                    ) -> tuple[list[StepBatch], Callable]:
    """The sequences of ``b`` in ``order`` (a permutation of its B rows), in chunks of
    ``size``, and ``join``: the per-chunk results (each (n, …)) back in batch order.
    Gathered with ``index_select``: torch 2.13's ``v[rows]`` takes 4× its time on the CPU
    (109 against 26 µs for 64 of 500 cars' map vectors)."""
    chunks = [StepBatch(**{k: v.index_select(0, order[r]) for k, v in b.__dict__.items()})
              for r in row_blocks(len(order), size)]
    return chunks, lambda parts: torch.cat(parts)[order.argsort()]


def _width(mask: torch.Tensor) -> torch.Tensor:
    """(B,) long: 1 + the last valid slot of each sequence of ``mask`` (B, T, K), over its
    steps (0 if none) — the slots a chunk trimmed to this sequence keeps."""
    slots = torch.arange(1, mask.shape[-1] + 1)
    return (mask.reshape(len(mask), -1, mask.shape[-1]) * slots).amax((1, 2))


def _packed(x: torch.Tensor, mask: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Tokens x (N, L, d) and their mask (N, L) with each row's valid tokens first (in their
    order) and the padding cut to the busiest row's: a chunk trimmed to its busiest agent
    row and its busiest map row pads twice (one car has many agents, another many pieces).
    The fusion has no positions — attention is blind to the order of its keys —, so the
    step token (first, always valid) comes out the same up to rounding."""
    lp = max(int(mask.sum(1).max()), 1) if mask.numel() else mask.shape[1]
    if lp == mask.shape[1]:
        return x, mask
    idx = torch.argsort((~mask).to(torch.int8), dim=1, stable=True)[:, :lp]
    return x.gather(1, idx[..., None].expand(-1, -1, x.shape[-1])), mask.gather(1, idx)


def _mlp(d_in: int, d: int) -> nn.Sequential:
    return nn.Sequential(nn.Linear(d_in, d), nn.LayerNorm(d), nn.ReLU(), nn.Linear(d, d))


class VectorEncoder(nn.Module):
    """Vectors (..., n, 4) and mask (..., n) → element embeddings (..., d).

    PointNet-style: a per-vector layer, max-pooling over the element's vectors, then an
    MLP on the pooled feature — the wide layers run once per element, not per vector
    (the vectors outnumber the elements 6 : 1, and this is most of a decision's cost).

    The per-vector layer is one matrix product that also carries its bias and the mask:
    each vector's 7 features get a 1 (the bias row) and its padding flag, whose weight
    row is −1e30, so a padding vector can never be the maximum. ReLU commutes with the
    max, so it acts on the pooled (n× smaller) feature, and an element without vectors
    pools to relu(−1e30) = 0 — the same embeddings as relu, zeroing the padding and
    pooling, without three passes over the (…, n, d) tensor.
    """

    PADDING = -1e30  # the padding flag's weight: far below any real pre-activation

    def __init__(self, d: int) -> None:
        super().__init__()
        self.point = nn.Linear(7, d)
        self.mlp = _mlp(d, d)

    def forward(self, vec: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        delta = vec[..., 2:] - vec[..., :2]
        length = delta.norm(dim=-1, keepdim=True)
        pad = (~mask[..., None]).to(vec.dtype)
        feats = torch.cat([vec, delta / length.clamp_min(1e-3), length,
                           torch.ones_like(length), pad], dim=-1)  # (..., n, 9)
        w = self.point.weight
        w = torch.cat([w, self.point.bias[:, None], w.new_full((w.shape[0], 1), self.PADDING)],
                      dim=1)  # (d, 9)
        pooled = torch.relu(F.linear(feats, w).amax(dim=-2))
        return self.mlp(pooled)


class Block(nn.Module):
    """Pre-norm transformer block; attention by scaled_dot_product_attention. Dropout acts
    on the residual branches only (attention-weight dropout costs a third of a CPU step)."""

    def __init__(self, d: int, heads: int, ff_mult: int, dropout: float) -> None:
        super().__init__()
        self.heads, self.dropout = heads, dropout
        self.norm1, self.norm2 = nn.LayerNorm(d), nn.LayerNorm(d)
        self.qkv, self.out = nn.Linear(d, 3 * d), nn.Linear(d, d)
        self.ff = nn.Sequential(nn.Linear(d, ff_mult * d), nn.GELU(), nn.Linear(ff_mult * d, d))
        self.drop = nn.Dropout(dropout)

    def split(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """(N, L, d) → q, k, v each (N, heads, L, d / heads)."""
        n, length, d = x.shape
        qkv = self.qkv(self.norm1(x)).view(n, length, 3, self.heads, d // self.heads)
        return qkv.permute(2, 0, 3, 1, 4).unbind(0)

    def finish(self, x: torch.Tensor, attn: torch.Tensor) -> torch.Tensor:
        """Residual of the attention output (N, heads, L, dh), then the feed-forward."""
        n, _, length, _ = attn.shape
        x = x + self.drop(self.out(attn.transpose(1, 2).reshape(n, length, -1)))
        return x + self.drop(self.ff(self.norm2(x)))

    def first_only(self, x: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """The block's output (N, 1, d) at position 0 only — all the last fusion layer is
        needed for (the step token). Equal to ``forward(x, mask)[:, :1]`` up to rounding,
        without the keys and values of the L elements: with one query, its scores are
        ``h_i · (W_kᵀ q)`` per head (the key bias adds the same to every score, which the
        softmax ignores) and its output ``W_v (Σ p_i h_i) + b_v`` (the weights sum to 1) —
        two (heads × d) products with the normed elements h instead of their (L × 2d)
        projection: a tenth of the fusion's product FLOPs; its time on 405 city cars, one
        thread, 210.9 → 202.1 ms (the scene tokens within 8.3e-7)."""
        n, _, d = x.shape
        dh = d // self.heads
        h = self.norm1(x)
        w, b = self.qkv.weight, self.qkv.bias
        q = F.linear(h[:, :1], w[:d], b[:d]).view(n, self.heads, dh)  # (N, heads, dh)
        wk, wv = w[d:2 * d].view(self.heads, dh, d), w[2 * d:].view(self.heads, dh, d)
        u = torch.einsum("nhe,hed->nhd", q, wk) * dh ** -0.5  # (N, heads, d)
        scores = torch.bmm(u, h.transpose(1, 2))  # (N, heads, L)
        p = torch.softmax(torch.where(mask[:, None, :], scores, float("-inf")), -1)
        pooled = torch.bmm(p, h)  # (N, heads, d): Σ p_i h_i
        attn = torch.einsum("nhd,hed->nhe", pooled, wv) + b[2 * d:].view(self.heads, dh)
        return self.finish(x[:, :1], attn[:, :, None])

    def forward(self, x: torch.Tensor, mask: torch.Tensor | None = None,
                causal: bool = False) -> torch.Tensor:
        """x (N, L, d); mask (N, L) bool keys that may be attended to."""
        q, k, v = self.split(x)
        attn_mask = None if mask is None else mask[:, None, None, :]
        attn = F.scaled_dot_product_attention(q, k, v, attn_mask=attn_mask,
                                              is_causal=causal and attn_mask is None)
        return self.finish(x, attn)


def rope(x: torch.Tensor, pos: torch.Tensor) -> torch.Tensor:
    """Rotary position embedding of x (N, heads, L, dh) at integer positions pos (N, L).

    Attention scores then depend on position differences only, so keys cached at their
    absolute step stay valid while a sliding window moves on.
    """
    dh = x.shape[-1]
    freq = 10000.0 ** (-torch.arange(0, dh, 2, device=x.device, dtype=x.dtype) / dh)
    ang = pos[:, None, :, None].to(x.dtype) * freq  # (N, 1, L, dh/2)
    cos, sin = ang.cos(), ang.sin()
    x1, x2 = x[..., 0::2], x[..., 1::2]
    return torch.stack([x1 * cos - x2 * sin, x1 * sin + x2 * cos], dim=-1).flatten(-2)


class KigrasModel(nn.Module):
    """See the module docstring. ``forward(batch, targets) -> (logits, loss)``."""

    def __init__(self, cfg: ModelConfig = ModelConfig()) -> None:
        super().__init__()
        self.cfg = cfg
        d = cfg.d_model
        self.agent_encoder = VectorEncoder(d)
        self.map_encoder = self.agent_encoder if cfg.unified else VectorEncoder(d)
        self.agent_type = nn.Embedding(len(AgentType), d)
        self.ego = nn.Parameter(torch.zeros(d))
        self.velocity = nn.Linear(2, d)
        self.map_type = nn.Embedding(len(MapType), d)
        self.signal = nn.Embedding(len(SignalState), d)
        self.on_route = nn.Embedding(2, d) if cfg.route else None
        self.step_query = nn.Parameter(torch.randn(d) * 0.02)
        self.prev_action = nn.Embedding(cfg.num_actions + 1, d) if cfg.u_embedding else None
        block = lambda: Block(d, cfg.heads, cfg.ff_mult, cfg.dropout)  # noqa: E731
        self.fusion = nn.ModuleList(block() for _ in range(cfg.fusion_layers))
        self.temporal = nn.ModuleList(block() for _ in range(cfg.temporal_layers * cfg.temporal))
        self.norm = nn.LayerNorm(d)
        self.head = nn.Linear(d, cfg.num_actions)

    def num_parameters(self) -> int:
        return sum(p.numel() for p in self.parameters())

    INFERENCE_CHUNK = 64  # step tokens fused at once without grad: stays in the caches

    def encode(self, b: StepBatch) -> torch.Tensor:
        """Scene tokens (B, T, d) of every step of the batch: :meth:`fuse` of the chunks of
        :meth:`encode_chunks`, side by side on torch's threads, one each
        (:func:`~kigras_sumo.parallel.thread_map`)."""
        workers = torch.get_num_threads()
        chunks, join = self.encode_chunks(b, workers)
        return join(thread_map(self.fuse, chunks, workers))

    def encode_chunks(self, b: StepBatch, workers: int) -> tuple[list[StepBatch], Callable]:
        """:meth:`encode` in parts: the batch's chunks and ``join``, which makes the scene
        tokens (B, T, d) of the batch from :meth:`fuse` of each chunk, in order. Without
        grad, with one step per sequence (a decision) and more sequences than
        INFERENCE_CHUNK per worker, chunks of INFERENCE_CHUNK sequences of similar token
        counts (agents and map pieces: each chunk is trimmed to its own busiest row): the
        same result as one pass, measured 10–15 % faster on two cores from 256 sequences
        on (as fast at 128); else the batch whole. By agents alone, the chunks of
        a 500-car decision on ``bench_cosim``'s city ran 36,844 token rows for the 29,781 its rows
        hold; by agents and map pieces 32,620 (map pieces are 46–64 a car there)."""
        n = b.prev.numel()
        if (torch.is_grad_enabled() or b.prev.shape[1] != 1
                or n <= self.INFERENCE_CHUNK * workers):
            return [b], lambda parts: parts[0]
        order = (_width(b.agent_mask) + _width(b.map_mask)).argsort(stable=True)
        return chunks_in_order(b, order, self.INFERENCE_CHUNK)

    def fuse(self, b: StepBatch) -> torch.Tensor:
        """Scene tokens (B, T, d) of the batch in one pass (:meth:`encode` may split it)."""
        b = b.trimmed()
        bt = b.prev.shape
        flat = lambda x: x.reshape(-1, *x.shape[2:])  # (B, T, …) → (B·T, …)  # noqa: E731
        agents = self.agent_encoder(flat(b.agent_vectors), flat(b.agent_mask)[..., None]
                                    .expand(-1, -1, 4))  # (N, Ka, d)
        agents = (agents + self.agent_type(flat(b.agent_type))
                  + self.velocity(flat(b.agent_velocity)))
        agents[:, 0] = agents[:, 0] + self.ego
        pieces = self.map_encoder(flat(b.map_vectors), flat(b.vector_mask))  # (N, M, d)
        pieces = pieces + self.map_type(flat(b.map_type)) + self.signal(flat(b.map_signal))
        if self.on_route is not None:
            pieces = pieces + self.on_route(flat(b.map_on_route).long())
        step = self.step_query.expand(agents.shape[0], 1, -1)
        if self.prev_action is not None:
            step = step + self.prev_action(flat(b.prev))[:, None]
        ones = torch.ones_like(flat(b.agent_mask)[:, :1])
        x, mask = _packed(torch.cat([step, agents, pieces], dim=1),
                          torch.cat([ones, flat(b.agent_mask), flat(b.map_mask)], dim=1))
        for blk in self.fusion[:-1]:
            x = blk(x, mask)
        return self.fusion[-1].first_only(x, mask)[:, 0].reshape(*bt, -1)

    def decode(self, h: torch.Tensor, start: torch.Tensor | None = None) -> torch.Tensor:
        """Logits (B, T, A) from scene tokens (B, T, d); ``start`` (B,) is each sequence's
        first absolute step (0 by default).

        Each step attends to itself and the W − 1 steps before it (W = max_steps) in every
        layer: plain causal attention for the trained lengths, and exactly what the KV cache
        computes when a vehicle drives on for longer.
        """
        b, t, _ = h.shape
        idx = torch.arange(t, device=h.device)
        pos = idx[None].expand(b, t) + (0 if start is None else start[:, None])
        band = None
        if t > self.cfg.max_steps:
            lag = idx[:, None] - idx[None, :]
            band = (lag >= 0) & (lag < self.cfg.max_steps)  # (T, T) allowed query → key
        for blk in self.temporal:
            q, k, v = blk.split(h)
            q, k = rope(q, pos), rope(k, pos)
            attn = F.scaled_dot_product_attention(q, k, v, attn_mask=band, is_causal=band is None)
            h = blk.finish(h, attn)
        return self.head(self.norm(h))

    def forward(self, batch: StepBatch, targets: torch.Tensor | None = None
                ) -> tuple[torch.Tensor, torch.Tensor | None]:
        """Logits (B, T, A); with targets (B, T) (−1 = none), the mean cross-entropy over
        valid steps."""
        logits = self.decode(self.encode(batch))
        if targets is None:
            return logits, None
        valid = batch.step_mask & (targets >= 0)
        loss = F.cross_entropy(logits[valid], targets[valid])
        return logits, loss

    def log_prob(self, batch: StepBatch, actions: torch.Tensor) -> torch.Tensor:
        """Σ over valid steps of log p(action) for each sequence: (B,). actions (B, T)."""
        logits, _ = self(batch)
        lp = torch.log_softmax(logits, -1).gather(-1, actions.clamp_min(0)[..., None])[..., 0]
        return (lp * (batch.step_mask & (actions >= 0))).sum(-1)
