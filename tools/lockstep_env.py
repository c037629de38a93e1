"""Two process environments timed round by round on the same simulation; prints JSON.

    python tools/lockstep_env.py --env OMP_WAIT_POLICY=PASSIVE [--env K=V …] [--base K=V …]
                                 [--turns 16] [--rounds 8] [--ahead] [--driven 500]
                                 [--grid 10] [--warmup 400] [--sublane 0.8] [--out F]

Some settings are read once per process — OpenMP's wait policy, the allocator's tunables,
torch's thread pool — and cannot alternate inside one simulation as ``paired_rounds.py``
does, while this machine's speed drifts by up to 2× within minutes, so separate runs a few
minutes apart cannot tell a 20 % change. Here two children run ``bench_cosim.py``'s
guarded city (``guarded_city.py``: the same network, demand and seed — the same
simulation, draw for draw), one with the ``--base`` environment and one with ``--base``
and ``--env``, and take turns: A runs ``--rounds`` decision rounds (0.5 simulated s each)
while B waits on its pipe (no CPU), then B runs the same simulated rounds, and so on for
``--turns`` turns each. The first round of a turn is not counted (the other process's
caches; with ``--ahead`` its worker finishing the job it had). Both see the same drift,
a turn apart; the spread of the turns' ratios says what is left of it.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_kinematics import emit, machine  # noqa: E402
from guarded_city import add_city_args  # noqa: E402

TAG = "@@lockstep "  # the protocol's lines on a child's stdout (SUMO writes there too)


def child(args: argparse.Namespace) -> int:
    """A child: warm up, say ready, then per ``go`` on stdin run ``args.rounds`` rounds
    and answer their wall times (ms); end on ``stop`` or end of input."""
    from guarded_city import guarded_city

    from kigras_sumo.constants import DT_MODEL

    with guarded_city(args) as (sim, ctl):
        per_round = round(DT_MODEL / sim.simulation.getDeltaT())
        print(TAG + json.dumps({"ready": True}), flush=True)
        for line in sys.stdin:
            if line.strip() != "go":
                break
            ms = []
            for _ in range(args.rounds):
                t0 = time.perf_counter()
                for _ in range(per_round):
                    sim.simulationStep()
                ms.append(1e3 * (time.perf_counter() - t0))
            print(TAG + json.dumps({"ms": ms, "driven": len(ctl.driven),
                                    "time_s": sim.simulation.getTime()}), flush=True)
    return 0


def _environ(pairs: list[str]) -> dict[str, str]:
    out = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        if not sep or not key:
            raise SystemExit(f"lockstep_env: expected KEY=VALUE, got {pair!r}")
        out[key] = value
    return out


def _answer(proc: subprocess.Popen) -> dict:
    """The child's next protocol line (its other output skipped)."""
    for line in proc.stdout:
        if line.startswith(TAG):
            return json.loads(line[len(TAG):])
    raise RuntimeError(f"lockstep_env: a child ended early (exit {proc.wait()})")


def _start(env: dict[str, str]) -> subprocess.Popen:
    cmd = [sys.executable, __file__, "--child", *sys.argv[1:]]
    return subprocess.Popen(cmd, env={**os.environ, **env}, stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, text=True, bufsize=1)


def turns(procs: list[subprocess.Popen], n: int) -> list[list[dict]]:
    """``n`` turns of each child, A then B, on the same simulated rounds."""
    for p in procs:
        _answer(p)  # ready: both warmed up (side by side; not timed)
    out: list[list[dict]] = [[] for _ in procs]
    for k in range(n):
        for i, p in enumerate(procs):
            p.stdin.write("go\n")
            out[i].append(_answer(p))
        print(f"turn {k + 1}/{n}: " + " / ".join(
            f"{np.median(o[-1]['ms'][1:]):.0f} ms" for o in out), file=sys.stderr)
    return out


def summary(runs: list[list[dict]]) -> dict:
    """Per child the median round (ms, first round of each turn left out) and real-time
    factor; per turn B's median over A's, and their median and quartiles."""
    med = [[float(np.median(t["ms"][1:])) for t in r] for r in runs]
    ratio = np.array(med[1]) / np.array(med[0])
    rounds = [float(np.median(np.concatenate([t["ms"][1:] for t in r]))) for r in runs]
    return {"round_ms": {"base": rounds[0], "env": rounds[1]},
            "real_time_factor": {"base": 500.0 / rounds[0], "env": 500.0 / rounds[1]},
            "env_over_base_by_turn": [round(float(x), 4) for x in ratio],
            "env_over_base": {"median": float(np.median(ratio)),
                              "quartiles": [float(np.quantile(ratio, q)) for q in (0.25, 0.75)],
                              "turns_env_faster": int((ratio < 1).sum()), "turns": len(ratio)},
            "driven_at_end": [r[-1]["driven"] for r in runs],
            "simulated_to_s": [r[-1]["time_s"] for r in runs]}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--env", action="append", default=[], metavar="K=V",
                   help="the second child's variables (on top of --base)")
    p.add_argument("--base", action="append", default=[], metavar="K=V",
                   help="both children's variables")
    p.add_argument("--turns", type=int, default=16)
    p.add_argument("--rounds", type=int, default=8, help="rounds a turn (one not counted)")
    add_city_args(p, 0.0)
    p.add_argument("--out", type=Path)
    p.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if args.child:
        return child(args)
    if not args.env or args.rounds < 2 or args.turns < 1:
        p.error("need --env K=V, --rounds ≥ 2 and --turns ≥ 1")
    base = _environ(args.base)
    procs = [_start(base), _start({**base, **_environ(args.env)})]
    try:
        runs = turns(procs, args.turns)
    finally:
        for q in procs:
            if q.stdin:
                q.stdin.close()
            q.wait()
    emit({"benchmark": "lockstep_env", "machine": machine(), "base": base,
          "env": _environ(args.env), "ahead": args.ahead, "grid": args.grid,
          "driven_asked": args.driven, "rounds_per_turn": args.rounds,
          "runs": runs, **summary(runs)}, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
