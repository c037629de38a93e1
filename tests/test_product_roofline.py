"""tools/product_roofline.py: the products of a call, recorded and replayed alone."""

import sys
from pathlib import Path

import torch
import torch.nn.functional as F
from torch.utils.flop_counter import FlopCounterMode

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
from product_roofline import count_cpu_attention, record_products, replay  # noqa: E402


def _work(x: torch.Tensor, w: torch.Tensor, q: torch.Tensor) -> torch.Tensor:
    h = F.gelu(F.linear(x, w))  # a product, then work that is none
    a = F.scaled_dot_product_attention(q, q, q, attn_mask=torch.ones(2, 1, 1, 7, dtype=bool))
    return h.sum() + (q @ q.transpose(-1, -2)).sum() + a.sum()


def test_the_replay_counts_the_flops_of_the_call_and_only_its_products():
    x, w, q = torch.randn(3, 5, 16), torch.randn(8, 16).t().contiguous().t(), \
        torch.randn(2, 4, 7, 8)
    count_cpu_attention()
    with torch.inference_mode():
        calls = record_products(lambda: _work(x, w, q))
        with FlopCounterMode(display=False) as fc:
            _work(x, w, q)
    names = [str(c.op) for c in calls]
    assert names == ["aten.linear.default", "aten.scaled_dot_product_attention.default",
                     "aten.matmul.default"]
    assert calls[0].args[1].stride == w.stride()  # the layout, not only the shape
    flops, seconds = replay(calls, trials=2)
    assert flops == fc.get_total_flops() > 0
    assert seconds > 0
