"""Two ways of running a guarded decision round, paired in one simulation; prints JSON.

    python tools/paired_rounds.py [--pair beside|chunk_order|against|ahead|look_share|view_split|
                                         main_threads|worker_threads]
                                  [--rev REV] [--shares A,B] [--grid 10] [--driven 500]
                                  [--window 30] [--warmup 400] [--sublane 0.8] [--out F]

On ``bench_cosim.py``'s city (the same cached network, demand, warm-up and attachment,
``--guard --junctions sumo``), the controller's decision rounds alternate between two
ways, ``A`` and ``B``, of the pair asked for:

- ``beside`` (default): ``sequential`` (the fusion on all threads,
  :func:`~kigras_sumo.parallel.thread_map`, then the guard's first look) against
  ``beside`` (the shipped way: the first look computed while the fusion runs,
  :func:`~kigras_sumo.parallel.beside_map`). Both draw the same actions to the bit.
- ``chunk_order``: the fusion's chunks of cars of similar agent counts (``agents``, the
  order before the twentieth session) against similar agent and map-piece counts
  (``tokens``, the shipped :meth:`~kigras_sumo.model.KigrasModel.encode_chunks`). The same
  scene tokens to 1e-6 (each chunk is trimmed to its own busiest row).
- ``against``: the guard's first look and guarded draw (``joint_guard.first_look``,
  ``guarded_sample`` and all they call: the rules, the nucleus draw) and the fusion's
  chunks, token packing and last layer (``model.chunks_in_order``, ``model._packed``,
  ``Block.first_only``) of commit
  ``--rev`` (``rev``, imported beside this tree by :mod:`other_tree`) against this tree's
  (``tree``). Only for commits whose draws are this tree's (check on a capture first,
  ``tools/same_draws.py``) and whose scene tokens are within rounding of its: the
  simulation must be the same either way.
- ``ahead``: the model in this process at the instant (``here``, the controller's
  default) against a round ahead in its worker process (``ahead``, ``run --ahead``:
  :mod:`kigras_sumo.sumo.ahead`). Each way keeps its own KV cache, which misses the
  other's rounds and takeovers, and a job ahead is used a round later than it would be
  — the driving differs a little from either way alone; the time of a round does not.
- ``look_share``: a round ahead (``run --ahead``), the share of the guard's view and first
  look the worker takes (``sumo/ahead.py``'s ``LOOK_SHARE``) at ``--shares``' two values
  (``share_a``, ``share_b``). The same draws to the bit either way (a row's view and look
  are its own), so the simulation is that of one way.
- ``view_split``: a round ahead, the guard's view built here and the worker's rows of it
  sent for its share of the first look (``here``: ``VIEW_SPLIT`` off) against the worker
  building and keeping its rows itself (``split``, the shipped way). The same draws.
- ``main_threads``: a round ahead, this process's torch threads ``two`` (the shipped
  default on two cores) against ``one``. The same draws.
- ``worker_threads``: a round ahead, the worker on ``one`` torch thread (the shipped way)
  against ``two``; each way its own worker and KV cache, as in ``ahead``.

So one simulation serves both; each round is timed twice — its decision alone, and the
whole round until the next decision (SUMO's steps and the controller's per-step work
included) — and its page faults are counted. The median over pairs of neighbouring
rounds of ``B / A`` is what to read: on this shared machine its speed drifts by up to 2×
within minutes, and a pair sees the same drift.
"""

from __future__ import annotations

import argparse
import resource
import sys
import time
from pathlib import Path

from kigras_sumo.parallel import sleeping_omp_threads

sleeping_omp_threads()  # as kigras-sumo run does: before torch is imported

import numpy as np  # noqa: E402
import torch  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_kinematics import emit, machine  # noqa: E402
from guarded_city import add_city_args, guarded_city  # noqa: E402

import kigras_sumo.model as model_module  # noqa: E402
import kigras_sumo.sumo.ahead as ahead_module  # noqa: E402
import kigras_sumo.sumo.controller as controller  # noqa: E402
from kigras_sumo.model import Block, StepBatch, chunks_in_order  # noqa: E402
from kigras_sumo.parallel import beside_map, thread_map  # noqa: E402
from kigras_sumo.sumo.ahead import LOOK_SHARE, VIEW_SPLIT  # noqa: E402

PAIRS = {"beside": ("sequential", "beside"), "chunk_order": ("agents", "tokens"),
         "against": ("rev", "tree"), "ahead": ("here", "ahead"),
         "look_share": ("share_a", "share_b"), "view_split": ("here", "split"),
         "main_threads": ("two", "one"), "worker_threads": ("one", "two")}
GUARD = {"first_look": controller.first_look, "guarded_sample": controller.guarded_sample}
FUSION = {"chunks_in_order": chunks_in_order, "first_only": Block.first_only,
          "_packed": model_module._packed}


def _sequential(fn, chunks, foreground):
    """beside_map's result, the fusion first on all threads, then the foreground."""
    return thread_map(fn, chunks, torch.get_num_threads()), foreground()


def _by_agents(model, b: StepBatch, workers: int):
    """``encode_chunks`` as before the twentieth session: chunks of similar agent counts."""
    n = b.prev.numel()
    if n <= model.INFERENCE_CHUNK * workers:
        return [b], lambda parts: parts[0]
    return chunks_in_order(b, b.agent_mask.sum((1, 2)).argsort(stable=True),
                           model.INFERENCE_CHUNK)


def _parts_of(package: str) -> dict:
    """``first_look`` and ``guarded_sample`` of ``package`` (:func:`other_tree.package_at`),
    called with the controller's arguments — this tree's dataclasses rebuilt as its own —,
    and its fusion's ``chunks_in_order``, ``_packed`` and ``Block.first_only``."""
    import importlib

    from other_tree import converted

    J = importlib.import_module(package + ".joint_guard")
    c = lambda x: converted(x, package)  # noqa: E731

    def first_look(ts, cfg, vocab, leaders=None, fence=None):
        return J.first_look(c(ts), c(cfg), c(vocab), leaders, fence)

    def guarded_sample(logits, ts, cfg, vocab, sampling, gen, *rest):
        return J.guarded_sample(logits, c(ts), c(cfg), c(vocab), c(sampling), gen, *rest)
    M = importlib.import_module(package + ".model")
    return {"first_look": first_look, "guarded_sample": guarded_sample,
            "chunks_in_order": M.chunks_in_order, "first_only": M.Block.first_only,
            "_packed": getattr(M, "_packed", lambda x, mask: (x, mask))}  # (before: none)


def _use(parts: dict) -> None:
    """The controller's guard and the model's fusion parts set to ``parts``' functions."""
    for name in GUARD:
        setattr(controller, name, parts[name])
    model_module.chunks_in_order, model_module._packed = parts["chunks_in_order"], parts["_packed"]
    Block.first_only = parts["first_only"]


def choose(ctl, pair: str, mode: str, other: dict | None = None) -> None:
    """Set the controller up to run its next round the ``mode`` way of ``pair`` (``other``:
    the ``against`` pair's functions of the other commit, the ``ahead`` pair's deciders)."""
    if pair == "beside":
        controller.beside_map = beside_map if mode == "beside" else _sequential
    elif pair in ("ahead", "worker_threads"):
        ctl.decider = other[mode]
    elif pair == "main_threads":
        torch.set_num_threads(2 if mode == "two" else 1)
    elif pair == "look_share":
        ahead_module.LOOK_SHARE = other[mode]
    elif pair == "view_split":
        ahead_module.VIEW_SPLIT = mode == "split"
    elif pair == "against":
        _use(other if mode == "rev" else {**GUARD, **FUSION})
    elif mode == "agents":
        ctl.model.encode_chunks = lambda b, w: _by_agents(ctl.model, b, w)
    else:
        ctl.model.__dict__.pop("encode_chunks", None)


def paired(sim, ctl, steps: int, pair: str = "beside", other: dict | None = None) -> dict:
    """Run ``steps`` SUMO steps with rounds alternating between the two ways of ``pair``;
    per way the decision and round times (s), in order."""
    modes = PAIRS[pair]
    times = {m: {"decide": [], "round": [], "faults": []} for m in modes}
    state = {"k": 0, "start": None, "faults": 0}
    decide = ctl._decide

    def timed(live, index):
        now, faults = time.perf_counter(), resource.getrusage(resource.RUSAGE_SELF).ru_minflt
        mode = modes[state["k"] % 2]
        if state["start"] is not None:  # the round of the other way just ended
            ended = times[modes[(state["k"] - 1) % 2]]
            ended["round"].append(now - state["start"])
            ended["faults"].append(faults - state["faults"])
        state["start"], state["faults"] = now, faults
        choose(ctl, pair, mode, other)
        decide(live, index)
        times[mode]["decide"].append(time.perf_counter() - now)
        state["k"] += 1

    ctl._decide, threads = timed, torch.get_num_threads()
    try:
        for _ in range(steps):
            sim.simulationStep()
    finally:
        ctl._decide, controller.beside_map = decide, beside_map
        if pair in ("ahead", "worker_threads"):
            first, second = PAIRS[pair]
            ctl.decider = other[first]
            other[second].close()
        torch.set_num_threads(threads)
        ahead_module.LOOK_SHARE, ahead_module.VIEW_SPLIT = LOOK_SHARE, VIEW_SPLIT
        _use({**GUARD, **FUSION})
        ctl.model.__dict__.pop("encode_chunks", None)
    return times


def summarise(times: dict, skip: int = 1) -> dict:
    """Medians of each way's times (ms) and of the pairs' ratios B / A, the first ``skip``
    rounds of each way left out (the worker thread and the caches start cold)."""
    out, (first, second) = {}, list(times)
    for part in ("decide", "round"):
        a, b = (times[m][part][skip:] for m in (first, second))
        n = min(len(a), len(b))
        out[part] = {**{f"{m}_ms_median": 1e3 * float(np.median(t))
                        for m, t in zip((first, second), (a, b), strict=True)},
                     f"{second}_over_{first}": float(np.median(np.divide(b[:n], a[:n]))),
                     "pairs": n}
    out["page_faults_per_round_median"] = {
        m: float(np.median(t["faults"][skip:])) for m, t in times.items()
        if t.get("faults", [])[skip:]}
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--pair", choices=sorted(PAIRS), default="beside")
    p.add_argument("--rev", default="HEAD", help="the other commit of --pair against")
    p.add_argument("--shares", default="0.45,0.55", help="the two shares of --pair look_share")
    add_city_args(p, 30.0)
    p.add_argument("--out", type=Path)
    args = p.parse_args(argv)
    other = None
    if args.pair == "against":
        from other_tree import package_at

        other = _parts_of(package_at(args.rev))
    args.ahead = args.ahead or args.pair in ("look_share", "view_split", "main_threads",
                                             "worker_threads")
    if args.pair == "look_share":
        other = dict(zip(PAIRS["look_share"], map(float, args.shares.split(",")), strict=True))
    with guarded_city(args) as (sim, ctl):
        if args.pair in ("ahead", "worker_threads"):  # the second way: a worker of its own
            from kigras_sumo.sumo.ahead import AheadModel

            first, second = PAIRS[args.pair]
            other = {first: ctl.decider,
                     second: AheadModel(ctl.model, ctl.takeover.capacity, ctl.static,
                                        ctl.guard.far_view_m,
                                        threads=2 if args.pair == "worker_threads" else 1)}
        times = paired(sim, ctl, round(args.window / sim.simulation.getDeltaT()), args.pair,
                       other)
        driven = len(ctl.driven)
    emit({"benchmark": "paired_rounds", "pair": args.pair, "machine": machine(),
          **({"rev": args.rev} if args.pair == "against" else {}),
          **({"shares": other} if args.pair == "look_share" else {}),
          "grid": args.grid, "driven_asked": args.driven, "driven_at_end": driven,
          "window_s": args.window, "threads": torch.get_num_threads(),
          **summarise(times)}, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
