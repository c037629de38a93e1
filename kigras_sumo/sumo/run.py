"""``kigras-sumo run``: a scenario with learned drivers, its outputs and a summary.

SUMO runs under libsumo with collision detection that sees moved vehicles
(``--collision.action warn --collision.check-junctions --collision.mingap-factor 0``),
with sublanes of SUBLANE_M (``--lateral-resolution``: SUMO's drivers see learned cars
across lane lines), and
writes FCD (with acceleration) and tripinfo into the output directory; the controller
takes over the selected vehicles; ``DIR/summary.json`` reports what happened.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable
from dataclasses import asdict
from pathlib import Path

from kigras_sumo.atomic import atomic_write
from kigras_sumo.constants import DT_LOG
from kigras_sumo.data.sumo_network import read_network
from kigras_sumo.guard import GuardConfig
from kigras_sumo.sampling import SamplingConfig
from kigras_sumo.sumo.controller import KigrasController, TakeoverConfig, add_listener
from kigras_sumo.sumo.record import network_of
from kigras_sumo.sumo.stats import RunStats, trip_summary

COLLISIONS = ["--collision.action", "warn", "--collision.check-junctions", "true",
              "--collision.mingap-factor", "0"]
SUBLANE_M = 0.8  # SUMO's sublane resolution (m) by default: its drivers see learned ones
# where they are — with whole lanes a learned car across a lane line is seen in one lane
# only, and SUMO's drivers in the other rear-end it or change lanes into it (measured on
# the freeway, 5 min, guard on: 85 collisions with learned cars with whole lanes, 41 at
# 0.8 m; docs/benchmarks.md, "Merges, lane ends,
# sublanes, pedestrians")


def sublane_args(resolution: float | None) -> list[str]:
    """SUMO options for a sublane resolution in m (None or 0: whole lanes)."""
    return ["--lateral-resolution", str(resolution)] if resolution else []


def run_command(cfg: Path, out: Path, seed: int, end: float | None, gui: bool,
                fcd: bool = True, sublane: float | None = SUBLANE_M) -> list[str]:
    out = out.resolve()  # SUMO may resolve relative output paths against the config's folder
    cmd = ["sumo-gui" if gui else "sumo", "-c", str(cfg), "--seed", str(seed),
           "--step-length", str(DT_LOG), "--no-step-log", "true", "--no-warnings", "true",
           "--tripinfo-output", str(out / "tripinfo.xml"), *COLLISIONS,
           *sublane_args(sublane)]
    if fcd:
        cmd += ["--fcd-output", str(out / "fcd.xml"), "--fcd-output.acceleration", "true"]
    return cmd + (["--end", str(end)] if end is not None else [])


def run(cfg: Path, out: Path, model, takeover: TakeoverConfig, end: float | None = None,
        gui: bool = False, progress: Callable[[float], None] | None = None,
        sampling: SamplingConfig = SamplingConfig(), fcd: bool = True,
        guard: GuardConfig | None = None, sublane: float | None = SUBLANE_M) -> dict:
    """Run the scenario to ``end`` (or its own end); returns (and writes) the summary.
    ``sublane``: SUMO's lateral resolution, m (None: whole lanes)."""
    import libsumo as sim

    out.mkdir(parents=True, exist_ok=True)
    net = read_network(network_of(cfg))
    if gui:
        import traci as sim  # noqa: F811 - sumo-gui needs traci
    sim.start(run_command(cfg, out, takeover.seed, end, gui, fcd, sublane))
    ctl = KigrasController(sim, model, net, takeover, sampling, guard)
    add_listener(sim, ctl)
    stats = RunStats()
    start = time.perf_counter()
    try:
        while sim.simulation.getMinExpectedNumber() > 0 and (
                end is None or sim.simulation.getTime() < end - 1e-9):
            sim.simulationStep()
            stats.update(sim, ctl)
            if progress is not None:
                progress(sim.simulation.getDeltaT())
        simulated = sim.simulation.getTime()
        ctl.detach()
    finally:
        sim.close()
    wall = time.perf_counter() - start
    summary = {"scenario": str(cfg), "simulated_s": simulated, "wall_s": wall,
               "real_time_factor": simulated / wall if wall > 0 else None,
               "vehicles_driven": ctl.counters.driven, "takeovers": ctl.counters.takeovers,
               "junction_handoffs": ctl.counters.handoffs, "decisions": ctl.counters.decisions,
               "decisions_per_s": ctl.counters.decisions / wall if wall > 0 else None,
               "releases": dict(ctl.counters.releases), "controller_errors": ctl.counters.errors,
               **stats.summary(ctl.counters.releases),
               "trips": trip_summary(out / "tripinfo.xml", ctl.counters.route_m),
               "guard": asdict(guard) if guard else None, "guarded_decisions": ctl.counters.guarded,
               "takeover": asdict(takeover), "sampling": asdict(sampling),
               "sublane_m": sublane or None}
    with atomic_write(out / "summary.json", "w") as f:
        json.dump(summary, f, indent=2)
    return summary
