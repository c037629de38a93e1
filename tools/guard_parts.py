"""The guard's parts timed on one real decision (a capture of ``tools/round_parts.py
--capture``); prints JSON.

    python tools/guard_parts.py CAPTURE [--threads 1] [--repeat 7] [--out F]

Each part alone, the best of ``--repeat`` calls: the first look (what the controller runs
beside the fusion) and inside it the hard lateral rules (fence, route keeping), the
curve speed and the rest of the mask; the draw with its second look, and inside it the
mask's softmax, the nucleus draw and the check of the drawn actions alone
(``surely_kept``) for the targets the second look visits. Compare code versions on the
same capture in the same sitting: the machine's speed drifts.
"""

from __future__ import annotations

import argparse
import pickle
import sys
import time
from pathlib import Path

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_kinematics import emit, machine  # noqa: E402


def best_ms(fn, repeat: int) -> float:
    """The fastest of ``repeat`` calls of ``fn()``, ms."""
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return round(1e3 * min(times), 2)


def parts(capture, repeat: int) -> dict:
    """Each part's best time (ms) on the captured ``guarded_sample`` arguments."""
    import kigras_sumo.guard as G
    import kigras_sumo.joint_guard as J
    from kigras_sumo.route_guard import curve_speed
    from kigras_sumo.sampling import sample

    (logits, ts, cfg, vocab, sampling, _, state, slot_rows, leaders, fence, _), _ = capture
    first = J.first_look(ts, cfg, vocab, leaders, fence)
    masked, _ = G.apply_mask(logits, first.unsafe)
    act = sample(masked, sampling, torch.Generator().manual_seed(0))
    plan = J.planned_velocity(state, vocab.decode(act.numpy()))
    planned, differs = J.with_plans(ts, slot_rows, plan, state[:, 2])
    rows = np.nonzero(differs)[0]
    sure = J.subset_keeps(cfg, vocab, leaders, first.own)
    out = {
        "first_look": lambda: J.first_look(ts, cfg, vocab, leaders, fence),
        "hard_lateral": lambda: G.hard_lateral(ts, cfg, vocab, fence),
        "curve_speed": lambda: curve_speed(ts, cfg.curve_lateral_accel, cfg.curve_decel),
        "guard_mask": lambda: G.guard_mask(ts, cfg, vocab, leaders, fence, first.own),
        "draw_and_second_look": lambda: J.guarded_sample(
            logits, ts, cfg, vocab, sampling, torch.Generator().manual_seed(0), state,
            slot_rows, leaders, fence, first),
        "apply_mask": lambda: G.apply_mask(logits, first.unsafe),
        "sample": lambda: sample(masked, sampling, torch.Generator().manual_seed(0)),
        "surely_kept": lambda: sure(rows, planned.rows(rows), act[torch.as_tensor(rows)]),
    }
    kept = int(sure(rows, planned.rows(rows), act[torch.as_tensor(rows)]).sum())
    return {"targets": len(act), "second_look_targets": len(rows), "surely_kept": kept,
            "ms": {name: best_ms(fn, repeat) for name, fn in out.items()}}


def capture_args(doc: str, argv: list[str] | None, **more: dict
                 ) -> tuple[argparse.Namespace, tuple]:
    """The options of a tool reading a capture (the file, ``--threads``, ``--out`` and
    ``more``: option → add_argument's keywords) parsed, the capture loaded and torch's
    threads set."""
    p = argparse.ArgumentParser(description=doc.splitlines()[0])
    p.add_argument("capture", type=Path)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--out", type=Path)
    for option, kw in more.items():
        p.add_argument(option, **kw)
    args = p.parse_args(argv)
    capture = load_capture(args.capture)
    torch.set_num_threads(args.threads)
    return args, capture


def load_capture(path: Path):
    """The pickled ``(args, kwargs)`` of one guarded draw (``round_parts.py --capture``);
    exits with a one-line error naming the file where it is not one."""
    try:
        with open(path, "rb") as f:
            return pickle.load(f)
    except (OSError, pickle.UnpicklingError, EOFError, AttributeError, ImportError) as e:
        sys.exit(f"{path}: not a capture of tools/round_parts.py --capture ({e})")


def main(argv: list[str] | None = None) -> int:
    from kigras_sumo.allocator import retain_freed_memory

    retain_freed_memory()  # the controller's heap: its temporaries without page faults
    args, capture = capture_args(__doc__, argv, **{"--repeat": {"type": int, "default": 7}})
    emit({"benchmark": "guard_parts", "machine": machine(), "capture": str(args.capture),
          "threads": args.threads, **parts(capture, args.repeat)}, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
