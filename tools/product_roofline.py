"""How fast the model's own matrix products run at their own shapes: a roofline for its size.

The GEMM roofline of ``bench_decisions.py`` is a 2,048² product, which runs at the core's
peak; the model's products are thin (64-d tokens, 16-d attention heads) and cannot. This
module records every product one call of a function runs (``linear``, ``matmul``, ``mm``,
``addmm``, ``bmm``, ``baddbmm`` and attention, with their shapes and strides), replays them
alone on random tensors of the same layout, and reports their FLOPs and the best time of
the replay — the FLOP/s the model's shapes allow when nothing else runs. The decision's
own rate can only be lower (its other work — GELU, LayerNorm, copies, token building,
sampling — adds time, not FLOPs).

    from product_roofline import record_products, replay
    calls = record_products(lambda: decide(...))
    flops, seconds = replay(calls)
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import torch
from torch.utils._python_dispatch import TorchDispatchMode

# the outermost product ops seen (in inference mode torch dispatches linear and attention
# undecomposed; what a recorded op calls inside is not recorded again)
_PRODUCTS = {torch.ops.aten.linear, torch.ops.aten.matmul, torch.ops.aten.mm,
             torch.ops.aten.addmm, torch.ops.aten.bmm, torch.ops.aten.baddbmm,
             torch.ops.aten.scaled_dot_product_attention,
             torch.ops.aten._scaled_dot_product_flash_attention_for_cpu}


@dataclass(frozen=True)
class TensorSpec:
    """A tensor's layout: shape, strides, dtype."""

    shape: tuple[int, ...]
    stride: tuple[int, ...]
    dtype: torch.dtype

    def make(self, gen: torch.Generator) -> torch.Tensor:
        """A tensor of this layout with random contents (bool: all True)."""
        t = torch.empty_strided(self.shape, self.stride, dtype=self.dtype)
        if self.dtype == torch.bool:
            return t.fill_(True)
        storage = t.as_strided((t.untyped_storage().nbytes() // t.element_size(),), (1,), 0)
        if storage.numel():
            storage.normal_(generator=gen)
        return t


@dataclass(frozen=True)
class Call:
    """One product: the op and its arguments, tensors as TensorSpecs."""

    op: object
    args: tuple
    kwargs: dict

    def materialise(self, gen: torch.Generator) -> tuple[tuple, dict]:
        real = lambda a: a.make(gen) if isinstance(a, TensorSpec) else a  # noqa: E731
        return tuple(real(a) for a in self.args), {k: real(v) for k, v in self.kwargs.items()}


def _spec(a):
    if isinstance(a, torch.Tensor):
        return TensorSpec(tuple(a.shape), tuple(a.stride()), a.dtype)
    return a


class _Recorder(TorchDispatchMode):
    def __init__(self) -> None:
        super().__init__()
        self.calls: list[Call] = []

    def __torch_dispatch__(self, func, types, args=(), kwargs=None):
        kwargs = kwargs or {}
        if func.overloadpacket in _PRODUCTS:
            self.calls.append(Call(func, tuple(_spec(a) for a in args),
                                   {k: _spec(v) for k, v in kwargs.items()}))
        return func(*args, **kwargs)


def record_products(fn: Callable[[], object]) -> list[Call]:
    """The products one call of ``fn`` runs, in order (run it on one thread: products on
    other threads are not seen)."""
    rec = _Recorder()
    with rec:
        fn()
    return rec.calls


def count_cpu_attention() -> None:
    """Teach torch's flop counter the CPU flash-attention kernel (it counts the CUDA ones
    only and would report 0 for every attention of the model on a CPU)."""
    from torch.utils import flop_counter as fc

    op = torch.ops.aten._scaled_dot_product_flash_attention_for_cpu
    if op not in fc.flop_registry and op.default not in fc.flop_registry:
        fc.register_flop_formula(op)(lambda q, k, v, *_, out_shape=None, **__:
                                     fc.sdpa_flop_count(q, k, v))


def replay(calls: list[Call], trials: int = 5) -> tuple[float, float]:
    """(FLOPs, seconds): torch's FLOP count of the products and the best of ``trials``
    timings of running them all, one after another, on random inputs."""
    from torch.utils.flop_counter import FlopCounterMode

    count_cpu_attention()
    gen = torch.Generator().manual_seed(0)
    inputs = [c.materialise(gen) for c in calls]
    with torch.inference_mode():
        with FlopCounterMode(display=False) as fc:
            for c, (args, kwargs) in zip(calls, inputs, strict=True):
                c.op(*args, **kwargs)
        best = float("inf")
        for _ in range(trials):
            t = time.perf_counter()
            for c, (args, kwargs) in zip(calls, inputs, strict=True):
                c.op(*args, **kwargs)
            best = min(best, time.perf_counter() - t)
    return float(fc.get_total_flops()), best
