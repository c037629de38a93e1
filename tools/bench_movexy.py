"""Cost of SUMO's ``moveToXY`` against the radius it searches for a lane; prints JSON.

    python tools/bench_movexy.py [--grid 10] [--vehicles 500] [--radii 100,30,10,5]
                                 [--repeat 3] [--out F]

In ``bench_cosim``'s city (built and cached by it), after 200 s of plain SUMO, moves the
first N vehicles to where they are (front bumper, SUMO angle, ``keepRoute=2`` as the
controller does) with each ``matchThreshold``, and times a call. SUMO scores every lane
of every edge within that radius, so the cost grows with it; the controller uses
``kigras_sumo.sumo.controller.MATCH_RADIUS_M``.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_cosim import ROOT, make_city  # noqa: E402
from bench_kinematics import emit, machine  # noqa: E402


def time_moves(sim, ids: list[str], radius: float, repeat: int) -> float:
    """Mean seconds of one moveToXY call at ``radius`` (m)."""
    where = {v: (sim.vehicle.getPosition(v), sim.vehicle.getAngle(v)) for v in ids}
    t0 = time.perf_counter()
    for _ in range(repeat):
        for v in ids:
            (x, y), a = where[v]
            sim.vehicle.moveToXY(v, "", -1, x, y, a, keepRoute=2, matchThreshold=radius)
    return (time.perf_counter() - t0) / (repeat * len(ids))


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--grid", type=int, default=10)
    p.add_argument("--vehicles", type=int, default=500)
    p.add_argument("--radii", default="100,30,10,5")
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--out", type=Path)
    args = p.parse_args(argv)
    import libsumo as sim

    cfg = make_city(ROOT / "out" / "bench_city" / f"grid{args.grid}", args.grid, 0.2)
    sim.start(["sumo", "-c", str(cfg), "--seed", "0"])
    try:
        while sim.simulation.getTime() < 200.0:
            sim.simulationStep()
        ids = list(sim.vehicle.getIDList())[:args.vehicles]
        radii = [float(r) for r in args.radii.split(",")]
        rows = [{"radius_m": r, "us_per_call": 1e6 * time_moves(sim, ids, r, args.repeat)}
                for r in radii]
    finally:
        sim.close()
    emit({"benchmark": "movexy", "machine": machine(), "grid": args.grid,
          "vehicles": len(ids), "rows": rows}, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
