"""Choosing actions from logits: top-p (the paper's), top-k, temperature, greedy.

All functions take logits (..., A) and a ``torch.Generator`` (seeded → reproducible) and
return action ids (...) long.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from kigras_sumo.parallel import SPLIT_ROWS, row_blocks, row_workers, thread_map


@dataclass(frozen=True)
class SamplingConfig:
    """``mode``: "top_p" (nucleus, the paper's), "top_k", "sample" (full distribution) or
    "greedy"; ``temperature`` > 0 divides the logits first."""

    mode: str = "top_p"
    top_p: float = 0.95
    top_k: int = 40
    temperature: float = 1.0

    def __post_init__(self) -> None:
        if self.mode not in ("top_p", "top_k", "sample", "greedy"):
            raise ValueError(f"SamplingConfig: unknown mode {self.mode!r}")
        if not 0.0 < self.top_p <= 1.0 or self.top_k < 1 or self.temperature <= 0.0:
            raise ValueError("SamplingConfig: need 0 < top_p ≤ 1, top_k ≥ 1, temperature > 0")


def _draw(probs: torch.Tensor, gen: torch.Generator | None) -> torch.Tensor:
    """One index per row of ``probs`` (B, N) (rows need not sum to 1), by inverse CDF: a
    uniform draw against the row's cumulative mass (6× faster than torch.multinomial
    here; the binary search of ``searchsorted`` counts the entries of the cumulative mass
    ≤ the draw without a pass over the row). Zero-probability entries are never drawn:
    a row whose draw lands on one (rounding at its end, or a row without mass) takes its
    most likely entry."""
    cum = probs.cumsum(-1)
    u = torch.rand(probs.shape[0], 1, generator=gen, dtype=cum.dtype,
                   device=gen.device if gen is not None else cum.device).to(cum.device)
    u = u * cum[:, -1:]
    idx = torch.searchsorted(cum, u, right=True)[:, 0].clamp_max(probs.shape[-1] - 1)
    bad = ~(probs.gather(-1, idx[:, None])[:, 0] > 0)
    if bad.any():
        idx = torch.where(bad, probs.argmax(-1), idx)
    return idx


def _descending(probs: torch.Tensor) -> torch.Tensor:
    """Each row's values sorted descending: on the CPU numpy's sort of the negated values
    in place (13× faster than torch.sort on 512 × 3,969 here; its rows split over torch's
    threads — numpy's sort releases the GIL, 2× on two cores), negated back — the same
    values as torch's ``sort(...).flip(-1)`` without its two copies; torch's elsewhere."""
    if probs.device.type != "cpu":
        return probs.sort(dim=-1, descending=True).values
    out = np.negative(probs.detach().numpy())
    workers = row_workers(len(out), SPLIT_ROWS)
    thread_map(lambda r: out[r].sort(axis=-1), row_blocks(len(out), -(-len(out) // workers)),
               workers)
    return torch.from_numpy(np.negative(out, out=out))


def _lower_bound(cum: np.ndarray, desc: np.ndarray, target: np.ndarray) -> np.ndarray:
    """``torch.searchsorted(cum - desc, target)`` (B,) of (B, A) rows and (B,) targets,
    without the (B, A) difference: torch's own binary search (its probes, its test
    ``!(mid ≥ target)``), the difference formed at the probes only — the same result
    bit for bit, 12 probes a row instead of a pass over 4,000 entries."""
    rows = np.arange(len(cum))
    start = np.zeros(len(cum), np.int64)
    end = np.full(len(cum), cum.shape[-1], np.int64)
    while (live := start < end).any():
        mid = start + ((end - start) >> 1)
        at = np.minimum(mid, cum.shape[-1] - 1)  # (rows done: any probe)
        right = live & ~(cum[rows, at] - desc[rows, at] >= target)
        start = np.where(right, mid + 1, start)
        end = np.where(live & ~right, mid, end)
    return start


def nucleus_mask(probs: torch.Tensor, p: float) -> torch.Tensor:
    """Which entries of each row of ``probs`` (B, A) are in its nucleus (B, A) bool: the
    most likely entries down to the first one at which their mass reaches p (entries
    tied with that one are kept too; zero-probability entries never are).

    The nucleus is everything ≥ its smallest member, the threshold; a row's threshold is
    > 0 whenever the row has mass (p < 1), so ``probs ≥ threshold`` keeps no zero. A
    row without mass (all zeros) keeps its maximum, i.e. all of it, as does p ≥ 1.
    """
    if p >= 1.0:  # all of it (a float cumulative sum may not reach 1 exactly)
        return (probs > 0) | (probs == probs.amax(-1, keepdim=True))  # ≥ 1 per row
    desc = _descending(probs)
    cum = desc.cumsum(-1)
    target = p * cum[:, -1:]  # the entries whose mass ahead (cum − desc, non-decreasing) < it
    if probs.device.type != "cpu":
        n = torch.searchsorted(cum - desc, target).clamp_min(1)
    else:
        n = torch.from_numpy(_lower_bound(cum.numpy(), desc.numpy(), target.numpy()[:, 0])
                             )[:, None].clamp_min(1)  # (B, 1)
    threshold = desc.gather(-1, n - 1)
    threshold = torch.where(threshold > 0, threshold, desc[:, :1])
    if probs.device.type != "cpu":
        return probs >= threshold
    return torch.from_numpy(probs.detach().numpy() >= threshold.detach().numpy())  # 1/3 of
    # torch's time (405 × 3,969: 1.04 against 0.35 ms)


def top_p_filter(logits: torch.Tensor, p: float) -> torch.Tensor:
    """Logits (..., A) with everything outside the smallest set of mass ≥ p set to −inf."""
    flat = logits.reshape(-1, logits.shape[-1])
    keep = nucleus_mask(torch.softmax(flat.float(), -1), p)
    return flat.masked_fill(~keep, float("-inf")).reshape(logits.shape)


def top_k_filter(logits: torch.Tensor, k: int) -> torch.Tensor:
    """Logits with all but the k largest set to −inf."""
    kth = logits.topk(min(k, logits.shape[-1]), dim=-1).values[..., -1:]
    return logits.masked_fill(logits < kth, float("-inf"))


def sample(logits: torch.Tensor, cfg: SamplingConfig = SamplingConfig(),
           generator: torch.Generator | None = None) -> torch.Tensor:
    """Action ids (...) from logits (..., A) according to ``cfg``."""
    if cfg.mode == "greedy":
        return logits.argmax(dim=-1)
    shape = logits.shape[:-1]
    flat = logits.reshape(-1, logits.shape[-1])
    if cfg.temperature != 1.0:  # (x / 1 is x: a pass saved)
        flat = flat / cfg.temperature
    if cfg.mode == "top_k":
        flat = top_k_filter(flat, cfg.top_k)
    probs = torch.softmax(flat.float(), -1)
    if cfg.mode == "top_p":
        probs = _kept(probs, nucleus_mask(probs, cfg.top_p))
    return _draw(probs, generator).reshape(shape)


def _kept(probs: torch.Tensor, keep: torch.Tensor) -> torch.Tensor:
    """``probs`` (B, A) with the entries outside ``keep`` (B, A bool) 0: the product with
    the mask, in numpy on the CPU (p · 1 = p, p · 0 = 0 for finite p ≥ 0: masked_fill's
    values, at a fifth of its time on 405 × 3,969 — 2.3 against 0.43 ms)."""
    if probs.device.type != "cpu":
        return probs.masked_fill(~keep, 0.0)
    return torch.from_numpy(probs.detach().numpy() * keep.numpy())
