"""The bench city warmed up, with the guarded controller attached, for the tools that time
its rounds (``paired_rounds.py``, ``round_parts.py``, ``bench_attach.py``): their shared
options and setup."""

from __future__ import annotations

import argparse
from collections.abc import Iterator
from contextlib import contextmanager

from bench_cosim import ROOT, make_city


def add_city_args(p: argparse.ArgumentParser, window: float) -> None:
    """The options of the city, the attachment and the timed window."""
    p.add_argument("--grid", type=int, default=10)
    p.add_argument("--period", type=float, default=0.2, help="randomTrips period (s)")
    p.add_argument("--driven", type=int, default=500)
    p.add_argument("--window", type=float, default=window, help="timed simulated seconds")
    p.add_argument("--warmup", type=float, default=400.0, help="plain-SUMO seconds first")
    p.add_argument("--sublane", type=float, default=0.8, metavar="M")
    p.add_argument("--ahead", action="store_true",
                   help="the model a round ahead in a process of its own (run --ahead)")


@contextmanager
def warm_city(args: argparse.Namespace) -> Iterator[tuple]:
    """``(sim, net, model)``: ``bench_cosim.py``'s city (the same cached network, demand,
    seed and collision options, ``args.sublane``) warmed up in plain SUMO for
    ``args.warmup`` s, and the shipped model; closed after."""
    import libsumo as sim

    from kigras_sumo.data.sumo_network import read_network
    from kigras_sumo.load import load_model
    from kigras_sumo.sumo.run import COLLISIONS, sublane_args

    cfg = make_city(ROOT / "out" / "bench_city" / f"grid{args.grid}", args.grid, args.period)
    net, model = read_network(cfg.parent / "city.net.xml"), load_model(None)
    sim.start(["sumo", "-c", str(cfg), "--seed", "0", *COLLISIONS, *sublane_args(args.sublane)])
    try:
        while sim.simulation.getTime() < args.warmup - 1e-9:
            sim.simulationStep()
        yield sim, net, model
    finally:
        sim.close()


@contextmanager
def guarded_city(args: argparse.Namespace) -> Iterator[tuple]:
    """``(sim, controller)``: the warmed-up city (:func:`warm_city`) with a guarded
    controller driving up to ``args.driven`` cars, junctions by SUMO, 5 s after attaching
    (takeover needs 1 s of history); detached and closed after."""
    import kigras_sumo.sumo.controller as controller
    from kigras_sumo.guard import GuardConfig
    from kigras_sumo.sumo.listener import add_listener

    with warm_city(args) as (sim, net, model):
        ctl = controller.KigrasController(sim, model, net, controller.TakeoverConfig(
            fraction=1.0, capacity=args.driven, junctions="sumo",
            ahead=getattr(args, "ahead", False)), guard=GuardConfig())
        add_listener(sim, ctl)
        for _ in range(50):
            sim.simulationStep()
        yield sim, ctl
        ctl.detach()
