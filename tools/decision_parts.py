"""A decision's time by part, on 1 … N threads; JSON out.

    python tools/decision_parts.py [--batch 512] [--threads 1,2] [--calls 8] [--guard]
                                   [--out F]

The same world and the same parts as ``bench_decisions.py`` (token building, the batch
tensors, the encoder, the cached temporal step, sampling — or with ``--guard`` the guard's
first look (the masks that read the world, not the logits: the controller runs them
beside the encoder) and the draw with its second look), each timed alone; the median
over the calls after two warm-ups. Where the two-thread speed-up of the whole falls
short of the GEMM's, the parts say which one stays serial.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_decisions import decision_inputs, decision_world  # noqa: E402
from bench_kinematics import emit, machine  # noqa: E402

from kigras_sumo.actions import ActionVocab  # noqa: E402
from kigras_sumo.guard import GuardConfig  # noqa: E402
from kigras_sumo.joint_guard import first_look, guarded_sample, slot_rows_of  # noqa: E402
from kigras_sumo.load import load_model  # noqa: E402
from kigras_sumo.rollout import token_batch  # noqa: E402
from kigras_sumo.sampling import SamplingConfig, sample  # noqa: E402
from kigras_sumo.tokens import build_tokens  # noqa: E402


@torch.inference_mode()
def parts(model, cache, call: tuple, calls: int) -> dict[str, float]:
    """Median seconds of each part of a decision (``call``: bench_decisions.decide's
    arguments) over ``calls`` calls (after two)."""
    world, targets, static, signals, route, prev, gen, guard = call
    times: dict[str, list[float]] = {}

    def timed(name, fn, *args):
        t = time.perf_counter()
        out = fn(*args)
        times.setdefault(name, []).append(time.perf_counter() - t)
        return out

    state = np.column_stack([world.xy[targets], world.yaw[targets], world.speed[targets]])
    rows = torch.from_numpy(targets)
    for _ in range(calls + 2):
        ts = timed("tokens", build_tokens, world, targets, static, signals, route)
        batch = timed("batch", token_batch, ts, prev)
        h = timed("encode", model.encode, batch)[:, 0]
        logits = timed("cache", cache.step, model, h, rows)
        if guard is None:
            timed("sample", sample, logits, SamplingConfig(), gen)
        else:
            look = timed("first_look", first_look, ts, guard, ActionVocab())
            timed("draw_and_second_look", guarded_sample, logits, ts, guard, ActionVocab(),
                  SamplingConfig(), gen, state, slot_rows_of(ts, targets, len(world.valid)),
                  None, None, look)
    return {k: float(np.median(v[2:])) for k, v in times.items()}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--batch", type=int, default=512)
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--calls", type=int, default=8)
    ap.add_argument("--guard", action="store_true")
    ap.add_argument("--out", type=Path)
    args = ap.parse_args()
    model = load_model(None)
    guard = GuardConfig() if args.guard else None
    b = args.batch
    cache, call = decision_inputs(decision_world(), model, b, np.random.default_rng(0),
                                  torch.Generator().manual_seed(0), guard)
    rows = []
    for n in map(int, args.threads.split(",")):
        torch.set_num_threads(n)
        p = parts(model, cache, call, args.calls)
        total = sum(p.values())
        rows.append({"threads": n, "seconds": p, "total_s": total, "decisions_per_s": b / total})
        print(f"{n} threads: " + ", ".join(f"{k} {1e3 * v:.1f}" for k, v in p.items())
              + f" ms; {b / total:.0f} decisions/s", file=sys.stderr)
    emit({"benchmark": "decision_parts", "machine": machine(), "batch": b,
          "guard": args.guard, "rows": rows}, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
