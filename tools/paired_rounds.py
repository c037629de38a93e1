"""The guard's first look beside the model's fusion, or after it: paired decision rounds in
one simulation; prints JSON.

    python tools/paired_rounds.py [--grid 10] [--driven 500] [--window 30] [--warmup 400]
                                  [--sublane 0.8] [--out F]

On ``bench_cosim.py``'s city (the same cached network, demand, warm-up and attachment,
``--guard --junctions sumo``), the controller's decision rounds alternate between the two
ways it can run a guarded decision: ``beside`` (the shipped way: the first look computed
while the fusion runs, :func:`~kigras_sumo.parallel.beside_map`) and ``sequential`` (the
fusion on all threads, :func:`~kigras_sumo.parallel.thread_map`, then the first look).
Both draw the same actions to the bit, so one simulation serves both; each round is
timed twice — its decision alone, and the whole round until the next decision (SUMO's
steps and the controller's per-step work included). The median over pairs of
neighbouring rounds of ``beside / sequential`` is what to read: on this shared machine
its speed drifts by up to 2× within minutes, and a pair sees the same drift.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_kinematics import emit, machine  # noqa: E402
from guarded_city import add_city_args, guarded_city  # noqa: E402

import kigras_sumo.sumo.controller as controller  # noqa: E402
from kigras_sumo.parallel import beside_map, thread_map  # noqa: E402

MODES = ("sequential", "beside")


def _sequential(fn, chunks, foreground):
    """beside_map's result, the fusion first on all threads, then the foreground."""
    return thread_map(fn, chunks, torch.get_num_threads()), foreground()


def paired(sim, ctl, steps: int) -> dict:
    """Run ``steps`` SUMO steps with rounds alternating between MODES; per mode the decision
    and round times (s), in order."""
    times = {m: {"decide": [], "round": []} for m in MODES}
    state = {"k": 0, "start": None}
    decide = ctl._decide

    def timed(live, index):
        now = time.perf_counter()
        mode = MODES[state["k"] % 2]
        if state["start"] is not None:  # the round of the other mode just ended
            times[MODES[(state["k"] - 1) % 2]]["round"].append(now - state["start"])
        state["start"] = now
        decide(live, index)
        times[mode]["decide"].append(time.perf_counter() - now)
        state["k"] += 1

    def chosen(fn, chunks, foreground):
        way = beside_map if MODES[state["k"] % 2] == "beside" else _sequential
        return way(fn, chunks, foreground)

    ctl._decide, controller.beside_map = timed, chosen
    try:
        for _ in range(steps):
            sim.simulationStep()
    finally:
        ctl._decide, controller.beside_map = decide, beside_map
    return times


def summarise(times: dict, skip: int = 1) -> dict:
    """Medians of each mode's times (ms) and of the pairs' ratios, the first ``skip``
    rounds of each mode left out (the worker thread and the caches start cold)."""
    out = {}
    for part in ("decide", "round"):
        a, b = (times[m][part][skip:] for m in MODES)
        n = min(len(a), len(b))
        out[part] = {**{f"{m}_ms_median": 1e3 * float(np.median(t))
                        for m, t in zip(MODES, (a, b), strict=True)},
                     "beside_over_sequential": float(np.median(np.divide(b[:n], a[:n]))),
                     "pairs": n}
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_city_args(p, 30.0)
    p.add_argument("--out", type=Path)
    args = p.parse_args(argv)
    with guarded_city(args) as (sim, ctl):
        times = paired(sim, ctl, round(args.window / sim.simulation.getDeltaT()))
        driven = len(ctl.driven)
    emit({"benchmark": "paired_rounds", "machine": machine(), "grid": args.grid,
          "driven_asked": args.driven, "driven_at_end": driven, "window_s": args.window,
          "threads": torch.get_num_threads(), **summarise(times)}, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
