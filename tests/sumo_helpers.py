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
