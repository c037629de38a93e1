"""How fast a lone learned car drives on an empty network; JSON out.

    python tools/probe_free_speed.py [--network freeway] [--route AB,BC,CD] [--seeds 8]
        [--end 60] [--guard] [--out F]

One car departs at 25 m/s on lane 2 of ``--route``, is taken over after its 1 s of
history and driven alone to ``--end`` (or its route's end), once per seed. Reports each
run's mean and last speed while driven, against the fastest lane speed limit of the
route — the model has no speed limit in its tokens, so this is what it learned free
driving to be. Used to rule out slow cruising as the cause of the freeway's capacity
loss (docs/benchmarks.md, "Lane changes: gap acceptance ahead, a heading cap").
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_kinematics import emit, machine  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def one_run(network: str, route: list[str], seed: int, end: float, guard: bool
            ) -> tuple[list[float], float]:
    """Speeds (m/s) of the lone car at every step it was driven after 10 s, and the
    fastest speed limit (m/s) on its route's lanes."""
    import libsumo as sim

    from kigras_sumo.guard import GuardConfig
    from kigras_sumo.sumo.controller import attach
    from kigras_sumo.sumo.run import COLLISIONS

    sim.start(["sumo", "-n", str(ROOT / f"networks/{network}/{network}.net.xml"),
               "--step-length", "0.1", "--no-step-log", "true", "--no-warnings", "true",
               *COLLISIONS])
    ctl = None
    try:
        sim.route.add("r", route)
        limit = max(sim.lane.getMaxSpeed(f"{e}_{k}") for e in route
                    for k in range(sim.edge.getLaneNumber(e)))
        sim.vehicle.add("car", "r", departSpeed="25", departLane="2")
        ctl = attach(sim, guard=GuardConfig() if guard else None, fraction=1.0, seed=seed)
        speeds = []
        while sim.simulation.getTime() < end - 1e-9:
            sim.simulationStep()
            if "car" not in sim.vehicle.getIDList():
                break
            if "car" in ctl.driven and sim.simulation.getTime() > 10.0:
                speeds.append(sim.vehicle.getSpeed("car"))
        return speeds, limit
    finally:
        if ctl is not None:
            ctl.detach()
        sim.simulationStep()
        sim.close()


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--network", default="freeway", help="a folder of networks/")
    ap.add_argument("--route", default="AB,BC,CD", help="comma-separated edges")
    ap.add_argument("--seeds", type=int, default=8)
    ap.add_argument("--end", type=float, default=60.0, help="simulated seconds per run")
    ap.add_argument("--guard", action="store_true", help="with the safety guard")
    ap.add_argument("--out", type=Path)
    args = ap.parse_args()
    runs, limit = [], None
    for seed in range(args.seeds):
        v, limit = one_run(args.network, args.route.split(","), seed, args.end, args.guard)
        runs.append({"seed": seed, "driven_steps": len(v),
                     "mean_speed": float(np.mean(v)) if v else None,
                     "last_speed": float(v[-1]) if v else None})
    emit({"tool": "probe_free_speed", "machine": machine(), "network": args.network,
          "route": args.route, "guard": args.guard, "end_s": args.end,
          "route_speed_limit": limit, "runs": runs}, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
