"""Benchmark model decisions (token building + forward with KV cache + sampling); JSON out.

    python tools/bench_decisions.py [--model PATH] [--batches 1,8,64,512,2048] [--guard]
                                    [--products-batch 512] [--out F]

A decision is what the simulator asks of the model for one vehicle every 0.5 s: build its
token set from the world, fuse the scene, one cached temporal step, sample an action. The
script reports decisions/s per batch size, the model's FLOPs per decision (torch's flop
counter, taught the CPU attention kernel it does not know, counted on one thread), the fp32
GEMM FLOP/s of this machine measured in the same run (the best of five timings, before
and after the batches), and the ratio of the model's achieved FLOP/s to that roofline.
Decisions use torch's threads (``OMP_NUM_THREADS``; the encoder's chunks, the guard's rows
and the nucleus sort run on them side by side).
``--guard``: with the safety guard (all its token-side rules) between the forward and the
sampling, as ``run --guard`` decides. ``one_thread_products`` (at ``--products-batch``):
on one thread, the GEMM peak, the decision's share of it, and its matrix products replayed
alone at their own shapes (``product_roofline.py``) — the share of the peak this model's
thin products reach at all, a ceiling for the decision's.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from kigras_sumo.parallel import sleeping_omp_threads

sleeping_omp_threads()  # as kigras-sumo run does: before torch is imported

import numpy as np  # noqa: E402
import torch  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_kinematics import emit, machine  # noqa: E402
from bench_tokens import make_grid, random_world  # noqa: E402
from product_roofline import count_cpu_attention, record_products, replay  # noqa: E402

from kigras_sumo.actions import ActionVocab  # noqa: E402
from kigras_sumo.data.sumo_network import lane_signals, read_network  # noqa: E402
from kigras_sumo.guard import GuardConfig  # noqa: E402
from kigras_sumo.joint_guard import guarded_sample, slot_rows_of  # noqa: E402
from kigras_sumo.kvcache import TemporalCache  # noqa: E402
from kigras_sumo.load import load_model  # noqa: E402
from kigras_sumo.model import KigrasModel, ModelConfig  # noqa: E402
from kigras_sumo.rollout import token_batch  # noqa: E402
from kigras_sumo.sampling import SamplingConfig, sample  # noqa: E402
from kigras_sumo.tokens import StaticMap, build_tokens  # noqa: E402


def gemm_flops(n: int = 2048, repeat: int = 4, trials: int = 5) -> float:
    """fp32 FLOP/s of an n × n product on torch's threads: the best of ``trials`` timings
    of ``repeat`` products — the roofline is what the machine can do, and one timing
    swung 116–154 GFLOP/s between two runs of the same day (2026-12-19)."""
    a, b = torch.randn(n, n), torch.randn(n, n)
    a @ b
    best = 0.0
    for _ in range(trials):
        t = time.perf_counter()
        for _ in range(repeat):
            a @ b
        best = max(best, 2 * n**3 * repeat / (time.perf_counter() - t))
    return best


@torch.inference_mode()
def decide(model, cache, world, targets, static, signals, route, prev, gen, guard=None):
    ts = build_tokens(world, targets, static, signals, route)
    h = model.encode(token_batch(ts, prev))[:, 0]
    logits = cache.step(model, h, torch.from_numpy(targets))
    if guard is None:
        return sample(logits, SamplingConfig(), gen)
    # every target is learned: the second look sees the others' plans
    state = np.column_stack([world.xy[targets], world.yaw[targets], world.speed[targets]])
    return guarded_sample(logits, ts, guard, ActionVocab(), SamplingConfig(), gen, state,
                          slot_rows_of(ts, targets, len(world.valid))).actions


def flops_per_decision(model, cache, args) -> float:
    """FLOPs of one decision (torch's counter: the matrix products and the attention)."""
    from torch.utils.flop_counter import FlopCounterMode

    count_cpu_attention()
    threads = torch.get_num_threads()
    torch.set_num_threads(1)  # the counter sees this thread only: no chunks on others
    try:
        with FlopCounterMode(display=False) as fc:
            decide(model, cache, *args)
    finally:
        torch.set_num_threads(threads)
    return fc.get_total_flops() / len(args[1])


def one_thread_products(model, cache, call, trials: int = 5) -> dict:
    """On one thread: the GEMM peak, one decision's time and FLOP/s, and its matrix
    products replayed alone at their own shapes (:mod:`product_roofline`) — how much of
    the peak the model's shapes allow at all, and how much of a decision they are."""
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        peak = gemm_flops()
        decide(model, cache, *call)
        best = float("inf")
        for _ in range(trials):
            t = time.perf_counter()
            decide(model, cache, *call)
            best = min(best, time.perf_counter() - t)
        flops, products_s = replay(record_products(lambda: decide(model, cache, *call)),
                                   trials)
    finally:
        torch.set_num_threads(threads)
    total = flops_per_decision(model, cache, call) * len(call[1])
    return {"batch": len(call[1]), "gemm_fp32_flops_1_thread": peak,
            "decision_s": best, "decision_flops": total,
            "decision_fraction_of_gemm": total / best / peak,
            "products_s": products_s, "products_flops": flops,
            "products_fraction_of_gemm": flops / products_s / peak,
            "products_share_of_decision_time": products_s / best}


def decision_world() -> tuple:
    """The benchmark's road network (a generated 12 × 12 grid), its StaticMap and its
    (signal-free) lane signals."""
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        net = read_network(make_grid(Path(tmp) / "g.net.xml", 12))
    return net, StaticMap.build(net.roadmap), lane_signals(net, {})


def decision_inputs(world3: tuple, model, b: int, rng: np.random.Generator,
                    gen: torch.Generator, guard: GuardConfig | None = None) -> tuple:
    """A fresh KV cache and ``decide``'s arguments for ``b`` targets in a random world of
    max(b, 500) agents on :func:`decision_world`'s network (5 % of its lanes on route)."""
    net, static, signals = world3
    world = random_world(net.roadmap, max(b, 500), rng)
    route = rng.random((b, len(net.roadmap.lane_ids))) < 0.05
    cache = TemporalCache(model, capacity=max(b, 500))
    prev = torch.full((b,), model.cfg.start_token)
    return cache, (world, np.arange(b), static, signals, route, prev, gen, guard)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", type=Path, help="model file (default: the shipped model, "
                                               "or an untrained one if none is shipped)")
    ap.add_argument("--batches", default="1,8,64,256,512,1024,2048")
    ap.add_argument("--repeat-s", type=float, default=3.0, help="seconds per batch size")
    ap.add_argument("--guard", action="store_true", help="with the safety guard")
    ap.add_argument("--products-batch", type=int, default=512,
                    help="batch of the one-thread product replay (0: none)")
    ap.add_argument("--out", type=Path)
    args = ap.parse_args()
    guard = GuardConfig() if args.guard else None
    try:
        model = load_model(args.model)
        which = str(args.model or "default")
    except Exception:  # noqa: BLE001 - benchmark an untrained net when none is shipped
        model, which = KigrasModel(ModelConfig()).eval(), "untrained"
    world3 = decision_world()
    rng = np.random.default_rng(0)
    gen = torch.Generator().manual_seed(0)
    roof = gemm_flops()  # measured again after the batches; the higher of the two counts
    rows, products = [], None
    for b in map(int, args.batches.split(",")):
        cache, call = decision_inputs(world3, model, b, rng, gen, guard)
        decide(model, cache, *call)  # warm up
        n, t = 0, time.perf_counter()
        while time.perf_counter() - t < args.repeat_s:
            decide(model, cache, *call)
            n += 1
        el = (time.perf_counter() - t) / n
        fl = flops_per_decision(model, cache, call)
        rows.append({"batch": b, "decisions_per_s": b / el, "seconds_per_call": el,
                     "flops_per_decision": fl, "achieved_flops": fl * b / el})
        if b == args.products_batch:
            products = one_thread_products(model, cache, call)
        print(f"batch {b:5d}: {b / el:9.0f} decisions/s, {fl / 1e6:.1f} MFLOP each",
              file=sys.stderr)
    roof = max(roof, gemm_flops())
    for r in rows:
        r["roofline_fraction"] = r["achieved_flops"] / roof
        print(f"batch {r['batch']:5d}: {r['roofline_fraction']:.1%} of the GEMM roofline "
              f"({roof / 1e9:.1f} GFLOP/s)", file=sys.stderr)
    result = {"machine": machine(), "model": which, "threads": torch.get_num_threads(),
              "guard": args.guard,
              "gemm_fp32_flops": roof, "rows": rows, "one_thread_products": products}
    if products:
        print(f"one thread, batch {products['batch']}: the decision at "
              f"{products['decision_fraction_of_gemm']:.1%} of the GEMM peak, its products "
              f"alone at {products['products_fraction_of_gemm']:.1%} "
              f"({products['products_share_of_decision_time']:.0%} of its time)",
              file=sys.stderr)
    emit(result, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
