"""Record the plugin's libsumo calls, replay them without the model: a SUMO crash in seconds.

    python tools/replay_calls.py record CONFIG.sumocfg CALLS.jsonl [--takeover 0.5]
        [--seed N] [--end S] [--no-guard] [--model PATH]
    python tools/replay_calls.py replay CALLS.jsonl [--until S] [--drop VID,…]
        [--window START END]

``record`` runs ``kigras-sumo run``'s simulation and writes one JSON line per call that
changes SUMO's state (MUTATORS, with the simulated time it was made at) after the SUMO
command line. ``replay`` starts SUMO with that command, steps it and makes the same calls
after each step — where the controller's listener made them — without the model, the
guard or torch; the calls of ``--drop``'s vehicles inside ``--window`` (all vehicles'
where ``--drop`` is empty) are left out. It runs in a child process, so a crash is a
result: JSON with ``crashed``, the child's exit status and the last simulated time it
reached. How the thirtieth session found the segfault of the random city's seed 1: the
model-free replay crashed at the same instant in 25 s instead of 4 min, and a dozen
replays bisected it to one ``moveToXY`` (``docs/benchmarks.md``).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

MUTATORS = ("moveToXY", "setPreviousSpeed", "setLaneChangeMode", "setRoute", "setSpeedFactor",
            "setSpeedMode", "slowDown", "remove", "changeTarget")


def record(config: Path, calls: Path, takeover: float, seed: int, end: float | None,
           guard: bool, model: str | None) -> dict:
    """Run the scenario as ``kigras-sumo run`` (no FCD) and write its calls to ``calls``."""
    from kigras_sumo.parallel import sleeping_omp_threads

    sleeping_omp_threads()
    import libsumo

    import kigras_sumo.sumo.run as run_module
    from kigras_sumo.guard import GuardConfig
    from kigras_sumo.load import load_model
    from kigras_sumo.sumo.controller import TakeoverConfig

    out = calls.open("w", buffering=1)  # line-buffered: what a crash leaves is complete
    command = run_module.run_command

    def noted(*a, **k):
        cmd = command(*a, **k)
        out.write(json.dumps({"cmd": cmd}) + "\n")
        return cmd

    run_module.run_command = noted
    for name in MUTATORS:
        _wrap(libsumo, name, out)
    summary = run_module.run(config, calls.parent / f"{calls.stem}_run", load_model(model),
                             TakeoverConfig(fraction=takeover, seed=seed), end=end, fcd=False,
                             guard=GuardConfig() if guard else None)
    return {"calls": str(calls), "simulated_s": summary["simulated_s"]}


def _wrap(libsumo, name: str, out) -> None:
    f = getattr(libsumo.vehicle, name)

    def logged(*a, **k):
        out.write(json.dumps({"t": round(libsumo.simulation.getTime(), 3), "f": name,
                              "a": list(a), "k": k}) + "\n")
        return f(*a, **k)

    setattr(libsumo.vehicle, name, logged)


def read_calls(calls: Path) -> tuple[list[str], dict[float, list[dict]]]:
    """The recorded SUMO command and the calls by simulated time (s, rounded to 1 ms)."""
    lines = calls.read_text().splitlines()
    by_time: dict[float, list[dict]] = defaultdict(list)
    for line in lines[1:]:
        c = json.loads(line)
        by_time[round(c["t"], 3)].append(c)
    return json.loads(lines[0])["cmd"], by_time


def replay_child(calls: Path, until: float, drop: set[str], window: tuple[float, float]) -> None:
    """Step SUMO and make the recorded calls (printing the time reached as it goes)."""
    import libsumo

    cmd, by_time = read_calls(calls)
    libsumo.start(cmd)
    while libsumo.simulation.getTime() < until - 1e-9 and (
            libsumo.simulation.getMinExpectedNumber() > 0):
        libsumo.simulationStep()
        t = round(libsumo.simulation.getTime(), 3)
        for c in by_time.get(t, ()):
            if window[0] <= t <= window[1] and (not drop or c["a"][0] in drop):
                continue
            try:
                getattr(libsumo.vehicle, c["f"])(*c["a"], **c["k"])
            except Exception:  # noqa: BLE001 - the controller caught the same failures
                pass
        print(f"{t}", flush=True)
    libsumo.close()


def replay(calls: Path, until: float, drop: str, window: tuple[float, float]) -> dict:
    """:func:`replay_child` in a child process: whether SUMO crashed, and where."""
    child = subprocess.run([sys.executable, __file__, "_child", str(calls), str(until), drop,
                            str(window[0]), str(window[1])], capture_output=True, text=True)
    reached = child.stdout.split()
    return {"crashed": child.returncode != 0, "returncode": child.returncode,
            "reached_s": float(reached[-1]) if reached else None, "drop": drop,
            "window_s": list(window)}


def main() -> int:
    if len(sys.argv) > 1 and sys.argv[1] == "_child":
        _, _, calls, until, drop, start, end = sys.argv
        replay_child(Path(calls), float(until), set(filter(None, drop.split(","))),
                     (float(start), float(end)))
        return 0
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="command", required=True)
    r = sub.add_parser("record")
    r.add_argument("config", type=Path)
    r.add_argument("calls", type=Path)
    r.add_argument("--takeover", type=float, default=0.5)
    r.add_argument("--seed", type=int, default=0)
    r.add_argument("--end", type=float)
    r.add_argument("--no-guard", action="store_true")
    r.add_argument("--model")
    p = sub.add_parser("replay")
    p.add_argument("calls", type=Path)
    p.add_argument("--until", type=float, default=float("inf"))
    p.add_argument("--drop", default="", help="vehicles whose calls are left out (all: empty)")
    p.add_argument("--window", type=float, nargs=2, default=(-1.0, -1.0),
                   metavar=("START", "END"), help="where calls are left out, simulated s")
    args = ap.parse_args()
    if args.command == "record":
        result = record(args.config, args.calls, args.takeover, args.seed, args.end,
                        not args.no_guard, args.model)
    else:
        result = replay(args.calls, args.until, args.drop, tuple(args.window))
    print(json.dumps(result, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
