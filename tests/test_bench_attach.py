"""tools/bench_attach.py: the gate runs the controller in attached blocks only (real
libsumo on the shipped intersection), and the pairs' ratio."""

import sys
from pathlib import Path

import pytest
import torch

from kigras_sumo.data.sumo_network import read_network
from kigras_sumo.model import KigrasModel, ModelConfig
from kigras_sumo.sumo.controller import KigrasController, TakeoverConfig
from kigras_sumo.sumo.listener import add_listener
from kigras_sumo.sumo.record import RecordConfig, sumo_command

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
from bench_attach import Gate, paired_blocks, summarise  # noqa: E402


def test_the_controller_runs_in_the_attached_blocks_only():
    import libsumo as sim

    sim.start(sumo_command(ROOT / "scenarios/intersection/intersection.sumocfg",
                           RecordConfig(seed=1)))
    try:
        for _ in range(100):
            sim.simulationStep()
        torch.manual_seed(0)
        model = KigrasModel(ModelConfig(d_model=16, heads=2, fusion_layers=1,
                                        temporal_layers=1, max_steps=6)).eval()
        ctl = KigrasController(sim, model, read_network(sim.simulation.getOption("net-file")),
                               TakeoverConfig(fraction=0.0))
        calls = []
        step = ctl.step
        ctl.step = lambda t=0.0: calls.append(t) or step(t)
        gate = Gate(ctl)
        add_listener(sim, gate)
        times = paired_blocks(sim, gate, blocks=4, steps_per_block=10)
        assert [len(times[m]) for m in ("plain", "attached")] == [2, 2]
        assert len(calls) == 20 and gate.on  # two attached blocks of ten steps; on after
        assert ctl.selected and not any(ctl.selected.values()) and not ctl.driven
        ctl.detach()
        sim.simulationStep()
        assert ctl.dropped and gate.dropped
    finally:
        sim.close()


def test_pairs_are_neighbouring_blocks_and_the_first_is_left_out():
    times = {"plain": [9.0, 1.0, 2.0, 2.0], "attached": [0.1, 1.02, 2.06, 2.02]}
    out = summarise(times)
    assert out["pairs"] == 3
    assert out["attached_over_plain"] == pytest.approx(1.02)
    assert out["plain_ms_median"] == pytest.approx(2000.0)
