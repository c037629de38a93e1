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
import signal
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import asdict
from pathlib import Path

from kigras_sumo.atomic import atomic_write
from kigras_sumo.constants import DT_LOG
from kigras_sumo.data.sumo_network import read_network
from kigras_sumo.errors import DataError
from kigras_sumo.guard import GuardConfig
from kigras_sumo.sampling import SamplingConfig
from kigras_sumo.sumo.controller import KigrasController, TakeoverConfig
from kigras_sumo.sumo.listener import add_listener
from kigras_sumo.sumo.record import config_step_length, network_of, start_sumo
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
                fcd: bool = True, sublane: float | None = SUBLANE_M,
                step_length: float = DT_LOG) -> list[str]:
    out = out.resolve()  # SUMO may resolve relative output paths against the config's folder
    cmd = ["sumo-gui" if gui else "sumo", "-c", str(cfg), "--seed", str(seed),
           "--step-length", str(step_length), "--no-step-log", "true", "--no-warnings", "true",
           "--tripinfo-output", str(out / "tripinfo.xml"), *COLLISIONS,
           *sublane_args(sublane)]
    if fcd:
        cmd += ["--fcd-output", str(out / "fcd.xml"), "--fcd-output.acceleration", "true"]
    return cmd + (["--end", str(end)] if end is not None else [])


class StopRequest:
    """Set by the first Ctrl-C of a run: the loop stops after the step it is in."""

    requested = False

    def __call__(self, signum, frame) -> None:
        self.requested = True
        signal.signal(signal.SIGINT, signal.default_int_handler)  # a second one interrupts


@contextmanager
def stop_on_interrupt() -> Iterator[StopRequest]:
    """While inside, the first SIGINT asks for a clean stop instead of raising mid-step
    (inside SUMO's step or the listener, where an exception would leave no summary).
    Off the main thread signals cannot be caught: the request then never comes."""
    stop = StopRequest()
    if threading.current_thread() is not threading.main_thread():
        yield stop
        return
    previous = signal.signal(signal.SIGINT, stop)
    try:
        yield stop
    finally:
        signal.signal(signal.SIGINT, previous)


def step_length_for(cfg: Path, asked: float | None) -> tuple[float, str | None]:
    """SUMO's step length for a run (s): ``asked``, else DT_LOG whatever the config says —
    with a note to say so where the config asks for another (a user's config is otherwise
    overridden silently). Raises DataError for a step that is not positive."""
    if asked is not None:
        if not asked > 0.0:
            raise DataError("--step-length", "must be positive (s)")
        return asked, None
    config = config_step_length(cfg)
    if abs(config - DT_LOG) <= 1e-9:
        return DT_LOG, None
    return DT_LOG, (f"{cfg}: stepping SUMO at {DT_LOG} s, not the config's {config:g} s "
                    f"(--step-length {config:g} to keep it)")


def sumo_end(sim) -> float | None:
    """The simulated time (s) SUMO's own binary would stop at: ``--end`` or the config's
    ``<time><end>`` (None: none set, run until no vehicle is left). libsumo and TraCI do
    not stop there by themselves — the client's loop must."""
    end = sim.simulation.getEndTime()
    return None if end < 0 else float(end)


def run(cfg: Path, out: Path, model, takeover: TakeoverConfig, end: float | None = None,
        gui: bool = False, progress: Callable[[float], None] | None = None,
        sampling: SamplingConfig = SamplingConfig(), fcd: bool = True,
        guard: GuardConfig | None = None, sublane: float | None = SUBLANE_M,
        on_span: Callable[[float, float | None], None] | None = None,
        step_length: float = DT_LOG) -> dict:
    """Run the scenario to ``end`` (or the config's end, or until no vehicle is left);
    returns (and writes) the summary. ``sublane``: SUMO's lateral resolution, m (None:
    whole lanes). ``step_length``: SUMO's, s, whatever the config says (the plugin's
    figures are measured at 0.1 s; the model decides every 0.5 s at any step length).
    ``on_span(begin, end)`` is called once SUMO has started, with the
    simulated times (s) the run spans (end None: unknown). A Ctrl-C stops the run after
    the current step; the summary of what was simulated is still written (with
    ``"interrupted": true``) along with SUMO's outputs."""
    import libsumo as sim

    out.mkdir(parents=True, exist_ok=True)
    net = read_network(network_of(cfg))
    if gui:
        import traci as sim  # noqa: F811 - sumo-gui needs traci
    start_sumo(sim, run_command(cfg, out, takeover.seed, end, gui, fcd, sublane, step_length), cfg)
    begin, end = sim.simulation.getTime(), sumo_end(sim)
    if on_span is not None:
        on_span(begin, end)
    ctl = KigrasController(sim, model, net, takeover, sampling, guard)
    add_listener(sim, ctl)
    stats = RunStats()
    start = time.perf_counter()
    try:
        with stop_on_interrupt() as stop:
            while not stop.requested and sim.simulation.getMinExpectedNumber() > 0 and (
                    end is None or sim.simulation.getTime() < end - 1e-9):
                sim.simulationStep()
                stats.update(sim, ctl)
                if progress is not None:
                    progress(sim.simulation.getDeltaT())
        simulated = sim.simulation.getTime() - begin  # the config may begin at 15:00:00
        ctl.detach()
    finally:
        sim.close()
    wall = time.perf_counter() - start
    summary = {"scenario": str(cfg), "begin_s": begin, "simulated_s": simulated, "wall_s": wall,
               "real_time_factor": simulated / wall if wall > 0 else None,
               "interrupted": stop.requested, **_counts(ctl, wall),
               **stats.summary(ctl.counters.releases),
               "trips": trip_summary(out / "tripinfo.xml", ctl.counters.route_m),
               "guard": asdict(guard) if guard else None,
               "takeover": asdict(takeover), "sampling": asdict(sampling),
               "step_length_s": step_length,
               "sublane_m": sublane or None}
    with atomic_write(out / "summary.json", "w") as f:
        json.dump(summary, f, indent=2)
    return summary


def _counts(ctl: KigrasController, wall: float) -> dict:
    """The controller's counters for the summary (decisions per wall-clock second)."""
    c = ctl.counters
    return {"vehicles_driven": c.driven, "takeovers": c.takeovers,
            "junction_handoffs": c.handoffs, "decisions": c.decisions,
            "decisions_per_s": c.decisions / wall if wall > 0 else None,
            "releases": dict(c.releases), "controller_errors": c.errors,
            "guarded_decisions": c.guarded, "second_looks": c.second_looks,
            "redrawn_decisions": c.redrawn, "shadow_holds": c.shadow_holds,
            "undrivable_selected": dict(c.undrivable),
            "model_worker_failure": ctl.decider.failure}
