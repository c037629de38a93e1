"""Where a guarded decision round's time goes, timed from inside the controller; prints JSON.

    python tools/round_parts.py [--grid 10] [--driven 500] [--window 20] [--warmup 400]
                                [--sublane 0.8] [--ahead] [--capture F [--capture-round 40]]
                                [--out F]

On ``bench_cosim.py``'s city (the same cached network, demand, warm-up and attachment,
``--guard --junctions sumo``), the controller's parts are wrapped with timers for
``--window`` simulated seconds: the listener, the decision, and inside it the tokens,
the guard's wider view (``with_far``), the segment where the fusion and the guard's
first look run side by side (``beside_map``),
the first look on its own thread, SUMO's leaders and fence, the KV cache, the draw and
its second look; and per step the release checks, the moves, the CTRA integration
(per decision instant, the shadow: ``sumo/shadow.py``). What
the listener does not cover is SUMO's own step (``sumo_and_rest_s``). ``floor_ms_per_round``:
the round as measured and the round without the fusion's cost (what no faster model can
go below, :func:`floor`). A sampling profiler
misreads this process (its threads trade the GIL; ``libsumo.simulationStep`` holds it):
time it from inside, as here.

``--ahead``: the model a round ahead in its worker process (``run --ahead``); the parts
then include the sends to the worker (``worker_submit``: a job that does not fit the
socket's buffer waits there for the worker to finish the job before it — mostly the job
ahead, when its fusion outlasts SUMO's steps), the wait for its answers
(``worker_wait``) and the next instant's predicted world (``next_world``);
``build_tokens`` and ``with_far`` count this process's share of the guard's view; and
``worker_busy_ms_per_round`` is the worker's own time a round by job (``logits``: the
job ahead and the newcomers'; ``view``; ``look``).

``--capture F`` also saves the arguments of one guarded draw (``guarded_sample``: the
token set, the logits, leaders, fence, the first look …; round ``--capture-round``) with
pickle, for timing the guard's parts on a real decision (``tools/guard_parts.py``).
"""

from __future__ import annotations

import argparse
import pickle
import sys
import time
from collections import defaultdict
from pathlib import Path

from kigras_sumo.parallel import sleeping_omp_threads

sleeping_omp_threads()  # as kigras-sumo run does: before torch is imported

import torch  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_kinematics import emit, machine  # noqa: E402
from guarded_city import add_city_args, guarded_city  # noqa: E402

import kigras_sumo.sumo.ahead as ahead  # noqa: E402
import kigras_sumo.sumo.controller as controller  # noqa: E402
from kigras_sumo.constants import DT_MODEL  # noqa: E402

MODULE_PARTS = ((controller, ("read_agents", "route_mask", "read_signals", "sumo_leaders",
                              "carriageway_fence", "first_look", "guarded_sample",
                              "next_world")),
                (ahead, ("build_tokens", "with_far", "token_batch", "beside_map"))
                )  # functions these modules call, by name
WORKER_PARTS = {"submit": "worker_submit", "submit_view": "worker_submit",
                "submit_look": "worker_submit", "collect": "worker_wait"}  # ahead: its worker's
CONTROLLER_PARTS = {"_decide": "decide", "_first_look": "first_look_with_its_inputs",
                    "_release_checks": "release_checks", "_paused_checks": "paused_checks",
                    "_select_new": "select_new", "_move": "move", "_integrate": "integrate",
                    "_take_over": "take_over", "_record_history": "record_history",
                    "_shadow": "shadow"}


def timed(fn, key: str, totals: dict):
    """``fn`` with its wall time added to ``totals[key]`` (s) at every call."""
    def wrapper(*args, **kwargs):
        start = time.perf_counter()
        try:
            return fn(*args, **kwargs)
        finally:
            totals[key] += time.perf_counter() - start
    return wrapper


def capturing(fn, path: Path, at: int):
    """``fn`` (guarded_sample) that pickles its arguments to ``path`` at its ``at``-th call."""
    calls = {"n": 0}

    def wrapper(*args, **kwargs):
        calls["n"] += 1
        if calls["n"] == at:
            tmp = path.with_suffix(path.suffix + ".tmp")
            with open(tmp, "wb") as f:
                pickle.dump((args, kwargs), f)
            tmp.replace(path)
        return fn(*args, **kwargs)
    return wrapper


def instrument(ctl, totals: dict, capture: Path | None = None, capture_round: int = 40):
    """Wrap the parts (module functions by name, the controller's methods) with timers;
    returns a function that undoes it."""
    saved = [(module, name, getattr(module, name)) for module, names in MODULE_PARTS
             for name in names]
    for module, name, fn in saved:
        wrapped = timed(fn, name, totals)
        if name == "guarded_sample" and capture is not None:
            wrapped = capturing(wrapped, capture, capture_round)
        setattr(module, name, wrapped)
    for name, key in CONTROLLER_PARTS.items():
        setattr(ctl, name, timed(getattr(ctl, name), key, totals))
    inner = [(ctl.decider.cache, {"step": "cache"})] if hasattr(ctl.decider, "cache") else []
    if getattr(ctl.decider, "worker", None) is not None:
        inner.append((ctl.decider.worker, WORKER_PARTS))
    for obj, names in inner:
        for name, key in names.items():
            setattr(obj, name, timed(getattr(obj, name), key, totals))

    def undo():
        for module, name, fn in saved:
            setattr(module, name, fn)
        for name in CONTROLLER_PARTS:
            ctl.__dict__.pop(name, None)
        for obj, names in inner:
            for name in names:
                obj.__dict__.pop(name, None)
    return undo


def summary(totals: dict, wall_s: float, listener_s: float, rounds: int) -> dict:
    """The parts (s over the window, and ms per decision round), SUMO's share."""
    parts = {k: round(v, 3) for k, v in sorted(totals.items(), key=lambda kv: -kv[1])}
    per_round = {k: round(1e3 * v / max(rounds, 1), 1) for k, v in parts.items()}
    return {"wall_s": round(wall_s, 3), "listener_s": round(listener_s, 3),
            "sumo_and_rest_s": round(wall_s - listener_s, 3), "rounds": rounds,
            "parts_s": parts, "parts_ms_per_round": per_round,
            "floor_ms_per_round": floor(totals, wall_s, listener_s, rounds)}


def floor(totals: dict, wall_s: float, listener_s: float, rounds: int) -> dict:
    """A round (ms) as measured, SUMO's own share of it, and the round the same code would
    take if the model's fusion cost nothing: the segment where the fusion and the guard's
    first look run side by side (``beside_map``) then lasts as long as the first look with
    its inputs — a floor no faster model lowers, only a cheaper guard, listener or SUMO."""
    per = lambda s: 1e3 * s / max(rounds, 1)  # noqa: E731
    fusion_only = max(totals.get("beside_map", 0.0)
                      - totals.get("first_look_with_its_inputs", 0.0), 0.0)
    fusion_only += totals.get("worker_wait", 0.0)  # --ahead: waiting for the model's worker
    without = wall_s - fusion_only
    return {"round": round(per(wall_s), 1), "sumo_and_rest": round(per(wall_s - listener_s), 1),
            "without_fusion": round(per(without), 1),
            "real_time_without_fusion": round(rounds * DT_MODEL / max(without, 1e-9), 3)}


def per_round(before: dict, after: dict, rounds: int) -> dict:
    """ms a round of each of ``after``'s running totals (s) since ``before``."""
    return {k: round(1e3 * (v - before.get(k, 0.0)) / max(rounds, 1), 1)
            for k, v in after.items()}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_city_args(p, 20.0)
    p.add_argument("--capture", type=Path, help="pickle one guarded draw's arguments here")
    p.add_argument("--capture-round", type=int, default=40)
    p.add_argument("--out", type=Path)
    args = p.parse_args(argv)
    with guarded_city(args) as (sim, ctl):
        totals: dict = defaultdict(float)
        ctl.step = timed(ctl.step, "listener", totals)
        undo = instrument(ctl, totals, args.capture, args.capture_round)
        worker = getattr(ctl.decider, "worker", None)
        busy = dict(worker.busy_s) if worker is not None else {}
        start = time.perf_counter()
        for _ in range(round(args.window / sim.simulation.getDeltaT())):
            sim.simulationStep()
        wall = time.perf_counter() - start
        undo()
        del ctl.step
        listener, rounds, driven = totals.pop("listener"), round(args.window / 0.5), len(ctl.driven)
        busy = per_round(busy, dict(worker.busy_s), rounds) if worker is not None else {}
    emit({"benchmark": "round_parts", "machine": machine(), "grid": args.grid,
          "driven_asked": args.driven, "driven_at_end": driven, "window_s": args.window,
          "real_time_factor": round(args.window / wall, 3), "threads": torch.get_num_threads(),
          **summary(totals, wall, listener, rounds),
          **({"worker_busy_ms_per_round": busy} if busy else {})}, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
