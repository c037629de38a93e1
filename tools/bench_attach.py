"""What attaching the plugin with nobody driven adds to SUMO's wall time, paired in one
simulation; prints JSON.

    python tools/bench_attach.py [--grid 10] [--window 120] [--block 1] [--warmup 400]
                                 [--sublane 0.8] [--out F]

The issue's target — with takeover 0 the plugin adds ≤ 5 % to plain SUMO's wall time —
is a few per cent, and ``bench_cosim.py``'s separate 30-s runs of plain SUMO and of
takeover 0 differ by ±20 % from sitting to sitting on this shared machine. Here one
simulation of ``bench_cosim.py``'s city (the same cached network, demand and warm-up)
has a controller attached with takeover 0, as ``kigras-sumo run --takeover 0`` (every
departing car looked at, nobody selected), behind a gate: blocks of ``--block`` simulated
seconds alternate between the controller's listener running and the gate answering SUMO
at once. What to read is the median over neighbouring blocks of ``attached / plain``; a
pair sees the same drift of the machine. A plain block still pays SUMO's call of the
gate (a few µs a step against SUMO's ~30 ms), so the overhead is, if anything, under-read
by that much. Vehicles departing during a plain block are not looked at when the
controller runs again (SUMO lists only the step's departures): with nobody selected,
that changes no one's driving.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from kigras_sumo.parallel import sleeping_omp_threads

sleeping_omp_threads()  # as kigras-sumo run does: before torch is imported

import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_kinematics import emit, machine  # noqa: E402
from guarded_city import warm_city  # noqa: E402

MODES = ("plain", "attached")


class Gate:
    """A step listener for :func:`~kigras_sumo.sumo.listener.add_listener` that calls the
    controller's ``step`` only while ``on``; answers SUMO at once otherwise."""

    def __init__(self, controller) -> None:
        self.controller, self.on, self.listener_id = controller, False, None

    @property
    def dropped(self) -> bool:
        return self.controller.dropped

    def step(self, t: float = 0.0) -> bool:
        return self.controller.step(t) if self.on else True


def paired_blocks(sim, gate: Gate, blocks: int, steps_per_block: int) -> dict:
    """Wall times (s) of ``blocks`` blocks of SUMO steps, alternating plain / attached."""
    times: dict = {m: [] for m in MODES}
    for k in range(blocks):
        mode = MODES[k % 2]
        gate.on = mode == "attached"
        start = time.perf_counter()
        for _ in range(steps_per_block):
            sim.simulationStep()
        times[mode].append(time.perf_counter() - start)
    gate.on = True
    return times


def summarise(times: dict, skip: int = 1) -> dict:
    """Median block times (ms) per mode, the median of the neighbouring pairs'
    ``attached / plain`` and its interquartile range; the first ``skip`` pairs left out."""
    a, b = (np.asarray(times[m][skip:]) for m in MODES)
    n = min(len(a), len(b))
    ratio = b[:n] / a[:n]
    return {"plain_ms_median": 1e3 * float(np.median(a)),
            "attached_ms_median": 1e3 * float(np.median(b)),
            "attached_over_plain": float(np.median(ratio)),
            "attached_over_plain_iqr": [float(q) for q in np.percentile(ratio, [25, 75])],
            "pairs": int(n)}


def run(args: argparse.Namespace) -> dict:
    """The city, warmed up, with a gated takeover-0 controller; the paired blocks."""
    from kigras_sumo.sumo.controller import KigrasController, TakeoverConfig
    from kigras_sumo.sumo.listener import add_listener

    with warm_city(args) as (sim, net, model):
        ctl = KigrasController(sim, model, net, TakeoverConfig(fraction=0.0, junctions="sumo"))
        gate = Gate(ctl)
        add_listener(sim, gate)
        gate.on = True
        sim.simulationStep()  # the first call looks at every car present
        steps = max(round(args.block / sim.simulation.getDeltaT()), 1)
        blocks = 2 * max(round(args.window / (2 * args.block)), 2)
        times = paired_blocks(sim, gate, blocks, steps)
        vehicles = sim.vehicle.getIDCount()
        ctl.detach()
        sim.simulationStep()  # the listener answers False: SUMO drops it
    return {"vehicles_in_network_at_end": vehicles, "driven": len(ctl.driven),
            "selected": sum(ctl.selected.values()), **summarise(times)}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--grid", type=int, default=10)
    p.add_argument("--period", type=float, default=0.2, help="randomTrips period (s)")
    p.add_argument("--window", type=float, default=120.0, help="timed simulated seconds")
    p.add_argument("--block", type=float, default=1.0, help="simulated seconds per block")
    p.add_argument("--warmup", type=float, default=400.0, help="plain-SUMO seconds first")
    p.add_argument("--sublane", type=float, default=0.8, metavar="M")
    p.add_argument("--out", type=Path)
    args = p.parse_args(argv)
    emit({"benchmark": "attach_overhead", "machine": machine(), "grid": args.grid,
          "window_s": args.window, "block_s": args.block, "warmup_s": args.warmup,
          "sublane_m": args.sublane, **run(args)}, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
