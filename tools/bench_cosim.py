"""Benchmark the SUMO plugin on a city-size scenario; prints JSON.

    python tools/bench_cosim.py [--grid 10] [--driven 0,100,500,1000] [--window 30]
                                [--warmup 400] [--model PATH] [--guard] [--sublane M]
                                [--junctions kigras|sumo] [--ahead off|on|both]
                                [--repeat N] [--out F]

Builds (once, cached under ``out/bench_city``) a ``netgenerate`` grid of N × N signalised
junctions (200 m blocks, 2 lanes per direction, 50 km/h) and ``randomTrips`` demand that
keeps well over 1,000 vehicles in the network. For each count N of driven vehicles, a
fresh libsumo run is warmed up for ``--warmup`` simulated seconds in plain SUMO, then the
controller is attached (``fraction=1``, ``capacity=N``: at most N driven at once; the
first 5 s of takeover are not timed) and ``--window`` simulated seconds are timed. The
same window in plain SUMO (no controller) and with the controller attached but driving
nobody are timed in the same run: the ratios are what to compare across machines.
``--repeat N`` runs N such sittings one after the other and adds their medians: on a
shared machine the speed drifts by up to 2× within minutes.
``--junctions kigras`` (the default here) keeps N cars driven all the time; with ``sumo``
(``run``'s default) those near a junction are SUMO's, and ``driven_mean`` says how many
the model drove on average.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import time
from pathlib import Path

from kigras_sumo.parallel import sleeping_omp_threads

sleeping_omp_threads()  # as kigras-sumo run does: before torch is imported

import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_kinematics import emit, machine  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def make_city(folder: Path, n: int, period: float) -> Path:
    """The grid network, its random trips and a .sumocfg (cached)."""
    import sumo

    folder.mkdir(parents=True, exist_ok=True)
    net, trips, cfg = folder / "city.net.xml", folder / "city.trips.xml", folder / "city.sumocfg"
    env = {"SUMO_HOME": sumo.SUMO_HOME, "PATH": f"{sumo.SUMO_HOME}/bin"}
    if not net.exists():
        subprocess.run([f"{sumo.SUMO_HOME}/bin/netgenerate", "--grid", "--grid.number", str(n),
                        "--grid.length", "200", "--grid.attach-length", "100",
                        "--default.lanenumber", "2", "--default.speed", "13.89",
                        "--tls.guess", "true", "--output-file", str(net)],
                       check=True, capture_output=True, env=env)
    if not trips.exists():
        subprocess.run([sys.executable, f"{sumo.SUMO_HOME}/tools/randomTrips.py", "-n", str(net),
                        "-o", str(trips), "-e", "3600", "-p", str(period), "--fringe-factor",
                        "5", "--min-distance", "600", "--seed", "1", "--validate"],
                       check=True, capture_output=True, env=env, cwd=folder)  # its routes.rou.xml
    cfg.write_text(f"""<configuration>
  <input><net-file value="{net.name}"/><route-files value="{trips.name}"/></input>
  <time><begin value="0"/><end value="3600"/><step-length value="0.1"/></time>
  <processing><time-to-teleport value="-1"/></processing>
  <report><no-step-log value="true"/><no-warnings value="true"/></report>
</configuration>
""")
    return cfg


def run_once(cfg: Path, net, model, driven: int | None, warmup: float, window: float,
             guard=None, sublane: float | None = None, junctions: str = "kigras",
             ahead: bool = False) -> dict:
    """One libsumo run: warm up, attach (unless ``driven`` is None), time the window."""
    import libsumo as sim

    from kigras_sumo.sumo.controller import KigrasController, TakeoverConfig
    from kigras_sumo.sumo.listener import add_listener
    from kigras_sumo.sumo.run import COLLISIONS, sublane_args

    sim.start(["sumo", "-c", str(cfg), "--seed", "0", *COLLISIONS, *sublane_args(sublane)])
    try:
        while sim.simulation.getTime() < warmup - 1e-9:
            sim.simulationStep()
        ctl = None
        if driven is not None:
            ctl = KigrasController(sim, model, net, TakeoverConfig(
                fraction=1.0 if driven else 0.0, capacity=max(driven, 1),
                junctions=junctions, ahead=ahead), guard=guard)
            add_listener(sim, ctl)
        for _ in range(50):  # takeover needs 1 s of history; not timed (plain SUMO too)
            sim.simulationStep()
        before = ctl.counters.decisions if ctl else 0
        vehicles, counts, t0 = [], [], time.perf_counter()
        steps = round(window / sim.simulation.getDeltaT())
        for k in range(steps):
            sim.simulationStep()
            if k % 50 == 0:
                vehicles.append(sim.vehicle.getIDCount())
                counts.append(len(ctl.driven) if ctl else 0)
        wall = time.perf_counter() - t0
        out = {"wall_s": wall, "real_time_factor": window / wall,
               "vehicles_in_network": float(sum(vehicles) / len(vehicles))}
        if ctl is not None:
            dec = ctl.counters.decisions - before
            out.update(driven_now=len(ctl.driven), driven_mean=float(np.mean(counts)),
                       decisions=dec, decisions_per_s=dec / wall,
                       controller_errors=ctl.counters.errors,
                       model_worker_failure=ctl.decider.failure)
        return out
    finally:
        if ctl is not None:
            ctl.detach()
        sim.close()


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--grid", type=int, default=10)
    p.add_argument("--period", type=float, default=0.2, help="randomTrips period (s)")
    p.add_argument("--driven", default="0,100,500,1000")
    p.add_argument("--window", type=float, default=30.0, help="timed simulated seconds")
    p.add_argument("--warmup", type=float, default=400.0, help="plain-SUMO seconds first")
    p.add_argument("--model", type=Path)
    p.add_argument("--guard", action="store_true", help="with the safety guard (as run --guard)")
    p.add_argument("--sublane", type=float, default=None, metavar="M",
                   help="SUMO's lateral resolution (default: whole lanes), plain SUMO too")
    p.add_argument("--junctions", choices=("kigras", "sumo"), default="kigras",
                   help="who drives junction crossings (run's default: sumo)")
    p.add_argument("--ahead", choices=("off", "on", "both"), default="off",
                   help="the model's forward a round ahead in a process of its own (run "
                        "--ahead); both: each count both ways, the ahead one as N_ahead")
    p.add_argument("--repeat", type=int, default=1,
                   help="sittings of plain SUMO and every count, one after the other (the "
                        "machine's speed drifts: the JSON adds each and their medians)")
    p.add_argument("--out", type=Path)
    args = p.parse_args(argv)
    from kigras_sumo.guard import GuardConfig

    guard = GuardConfig() if args.guard else None
    from kigras_sumo.data.sumo_network import read_network
    from kigras_sumo.load import load_model

    cfg = make_city(ROOT / "out" / "bench_city" / f"grid{args.grid}", args.grid, args.period)
    net, model = read_network(cfg.parent / "city.net.xml"), load_model(args.model)
    counts = [int(x) for x in args.driven.split(",")]
    repeats = [sitting(cfg, net, model, counts, args, guard) for _ in range(args.repeat)]
    out = {"benchmark": "cosim", "machine": machine(), "grid": args.grid,
           "lanes": len(net.roadmap.lane_ids), "window_s": args.window, "warmup_s": args.warmup,
           "guard": args.guard, "sublane_m": args.sublane, "junctions": args.junctions,
           "ahead": args.ahead,
           **repeats[0]}
    if args.repeat > 1:
        out["repeats"] = repeats
        out["median"] = {key: {k: float(np.median([r["driven"][key][k] for r in repeats]))
                               for k in ("real_time_factor", "wall_vs_plain_sumo")}
                         for key in repeats[0]["driven"]}
    emit(out, args.out)
    return 0


def sitting(cfg: Path, net, model, counts: list[int], args, guard) -> dict:
    """Plain SUMO, then each count of driven vehicles, one after the other."""
    plain = run_once(cfg, net, model, None, args.warmup, args.window, sublane=args.sublane)
    runs = {}
    ways = {"off": [False], "on": [True], "both": [False, True]}[args.ahead]
    for n in counts:
        for ahead in ways:
            key = f"{n}_ahead" if ahead and args.ahead == "both" else str(n)
            runs[key] = r = run_once(cfg, net, model, n, args.warmup, args.window, guard,
                                     args.sublane, args.junctions, ahead)
            r["wall_vs_plain_sumo"] = r["wall_s"] / plain["wall_s"]
            print(f"driven {key}: {r}", file=sys.stderr)
    return {"plain_sumo": plain, "driven": runs}


if __name__ == "__main__":
    sys.exit(main())
