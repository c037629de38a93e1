"""Helpers of the guard tests: a real libsumo run on a shipped network, tiny fixed policies."""

from __future__ import annotations

from contextlib import contextmanager
from pathlib import Path

import numpy as np
import torch

from kigras_sumo.actions import ActionVocab
from kigras_sumo.model import KigrasModel, ModelConfig

ROOT = Path(__file__).resolve().parents[1]


@contextmanager
def sumo_on(network: str, *extra: str):
    """libsumo running ``networks/<network>/<network>.net.xml`` (0.1 s steps, collisions
    checked as ``kigras-sumo run`` does, ``extra`` SUMO options); yields (sim,
    controllers): controllers appended there are detached before the close — libsumo keeps
    listeners across close() and start()."""
    import libsumo as sim

    from kigras_sumo.sumo.run import COLLISIONS

    sim.start(["sumo", "-n", str(ROOT / f"networks/{network}/{network}.net.xml"),
               "--step-length", "0.1", "--no-step-log", "true", "--no-warnings", "true",
               *COLLISIONS, *extra])
    controllers: list = []
    try:
        yield sim, controllers
    finally:
        for ctl in controllers:
            ctl.detach()
        sim.simulationStep()
        sim.close()


def netconvert(folder: Path, nodes: str, edges: str, *extra: str, name: str = "net") -> Path:
    """A network built by SUMO's netconvert in ``folder`` from the ``<node>`` and ``<edge>``
    elements given (``extra``: more netconvert options); returns its .net.xml."""
    import subprocess

    import sumo

    (folder / f"{name}.nod.xml").write_text(f"<nodes>{nodes}</nodes>")
    (folder / f"{name}.edg.xml").write_text(f"<edges>{edges}</edges>")
    net = folder / f"{name}.net.xml"
    subprocess.run([f"{sumo.SUMO_HOME}/bin/netconvert", "-n", str(folder / f"{name}.nod.xml"),
                    "-e", str(folder / f"{name}.edg.xml"), "-o", str(net), "--no-turnarounds",
                    *extra], check=True, capture_output=True)
    return net


def follower_sees(offset_m, remote: bool, each_step=None, steps: int = 75) -> tuple[bool, float]:
    """A car 100 m behind, in the next lane at 25 m/s, and one ahead in lane 0 at 15 m/s
    placed ``offset_m`` left of its lane's centre — by ``moveToXY`` (``remote``) or by
    SUMO's own sublane model — for ``steps`` × 0.1 s (at 75 both still on the first
    edge): whether the follower ever has it as its leader, and the follower's speed at the
    end (m/s). ``offset_m`` may be a function of the step (moved cars only);
    ``each_step(sim)``, if given, runs after each move, before the step."""
    with sumo_on("freeway", "--lateral-resolution", "0.8") as (sim, _):
        two_cars(sim, ("ahead", 0, 600.0, 15.0), ("behind", 1, 500.0, 25.0))
        x, y = sim.vehicle.getPosition("ahead")
        seen = False
        for step in range(steps):
            if remote:
                x += 1.5
                lateral = offset_m(step) if callable(offset_m) else offset_m
                sim.vehicle.moveToXY("ahead", "", -1, x, y + lateral, 90.0, keepRoute=2)
            elif step < 30:
                lateral = sim.vehicle.getLateralLanePosition("ahead")
                sim.vehicle.changeSublane("ahead", offset_m - lateral)
            if each_step is not None:
                each_step(sim)
            sim.simulationStep()
            leader = sim.vehicle.getLeader("behind", 100.0)
            seen |= leader is not None and leader[0] == "ahead"
        return seen, sim.vehicle.getSpeed("behind")


def two_cars(sim, ahead: tuple[str, int, float, float],
             behind: tuple[str, int, float, float]) -> None:
    """Two cars (id, lane, position m, speed m/s) on the freeway's route AB → CD, one step
    made: ``ahead`` kept at its speed in its lane (speed and lane-change modes 0),
    ``behind`` driven by SUMO, keeping its lane."""
    sim.route.add("r", ["AB", "BC", "CD"])
    for vid, lane, pos, speed in (ahead, behind):
        sim.vehicle.add(vid, "r", departLane=str(lane), departPos=str(pos),
                        departSpeed=str(speed))
    sim.simulationStep()
    sim.vehicle.setSpeedMode(ahead[0], 0)
    sim.vehicle.setLaneChangeMode(ahead[0], 0)
    sim.vehicle.setSpeed(ahead[0], ahead[3])
    sim.vehicle.setLaneChangeMode(behind[0], 0)


def fixed_policy(logit) -> KigrasModel:
    """A tiny model whose logits ignore the scene: ``logit(u)`` of the (A, 2) continuous
    actions u (acceleration, yaw rate), through the head's bias."""
    torch.manual_seed(0)
    model = KigrasModel(ModelConfig(d_model=16, heads=2, fusion_layers=1, temporal_layers=1,
                                    max_steps=6)).eval()
    u = ActionVocab().decode(np.arange(len(ActionVocab())))
    with torch.no_grad():
        model.head.weight.zero_()
        model.head.bias.copy_(torch.as_tensor(logit(u)))
    return model
