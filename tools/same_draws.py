"""Whether another commit's guard and draw give this tree's results to the bit, on a
capture of a real round (``tools/round_parts.py --capture F``); prints JSON.

    python tools/same_draws.py CAPTURE [--rev REV] [--seeds 5] [--threads 1] [--out F]

Both in one process (the other commit imported beside this tree, :mod:`other_tree`): the
first look's masks (``unsafe``, the hard lateral rules, the curve speed), the guarded
draws with their counters for ``--seeds`` generator seeds, and plain draws of the
unguarded logits in every sampling mode at temperatures 1 and 0.7. A change that keeps
all of them is one ``paired_rounds.py --pair against`` can time, and one that leaves a
simulation as it was.
"""

from __future__ import annotations

import importlib
import sys
from pathlib import Path

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_kinematics import emit, machine  # noqa: E402
from guard_parts import capture_args  # noqa: E402
from other_tree import converted, package_at  # noqa: E402


def outputs(package: str, capture, seeds: int) -> dict[str, np.ndarray]:
    """What ``package``'s guard and sampling make of the capture's arguments."""
    J = importlib.import_module(package + ".joint_guard")
    S = importlib.import_module(package + ".sampling")
    c = lambda x: converted(x, package)  # noqa: E731
    (logits, ts, cfg, vocab, sampling, _, state, slot_rows, leaders, fence, _), _ = capture
    ts, cfg, vocab = c(ts), c(cfg), c(vocab)
    first = J.first_look(ts, cfg, vocab, leaders, fence)
    out = {"unsafe": first.unsafe.numpy(), "hard": first.own.hard.numpy(),
           "curve": np.asarray(first.own.curve)}
    for s in range(seeds):
        d = J.guarded_sample(logits, ts, cfg, vocab, c(sampling),
                             torch.Generator().manual_seed(s), state, slot_rows, leaders,
                             fence, first)
        out[f"guarded_draw_{s}"] = np.concatenate([d.actions.numpy(),
                                                   [d.guarded, d.looked, d.redrawn]])
    for mode in ("top_p", "top_k", "sample", "greedy"):
        for temperature in (1.0, 0.7):
            draw = S.sample(logits, S.SamplingConfig(mode=mode, temperature=temperature),
                            torch.Generator().manual_seed(0))
            out[f"{mode}_{temperature}"] = draw.numpy()
    return out


def main(argv: list[str] | None = None) -> int:
    args, capture = capture_args(__doc__, argv, **{"--rev": {"default": "HEAD"},
                                                   "--seeds": {"type": int, "default": 5}})
    mine = outputs("kigras_sumo", capture, args.seeds)
    theirs = outputs(package_at(args.rev), capture, args.seeds)
    differ = {k: int(np.count_nonzero(mine[k] != theirs[k])) for k in mine
              if not np.array_equal(mine[k], theirs[k])}
    emit({"benchmark": "same_draws", "machine": machine(), "capture": str(args.capture),
          "rev": args.rev, "threads": args.threads, "compared": sorted(mine),
          "same": not differ, "entries_that_differ": differ}, args.out)
    return 0 if not differ else 1


if __name__ == "__main__":
    sys.exit(main())
