"""The controller with its model a round ahead in a worker process (``ahead=True``), on
the shipped intersection with real libsumo and a tiny model."""

import pytest
from test_controller import _model, _start, sim  # noqa: F401 - the fixture

from kigras_sumo.guard import GuardConfig
from kigras_sumo.sumo.controller import attach


@pytest.mark.parametrize("guard,step_length", [(GuardConfig(), 0.1), (None, 1.0)])
def test_decisions_a_round_ahead_drive_as_many_cars_without_errors(sim, guard,  # noqa: F811
                                                                   step_length, monkeypatch):
    import kigras_sumo.sumo.ahead as ahead

    monkeypatch.setattr(ahead, "LOOK_SPLIT_ROWS", 2)  # the guard's first look shared too
    _start(sim, step_length)
    ctl = attach(sim, _model(), guard=guard, fraction=1.0, ahead=True)
    for _ in range(round(30 / step_length)):
        sim.simulationStep()
    c = ctl.counters
    assert c.driven > 3 and c.decisions > 20 and c.errors == 0
    assert ctl.decider.failure is None and ctl.decider.worker.alive
    worker = ctl.decider.worker
    ctl.detach()
    assert ctl.decider.worker is None and not worker.alive  # the worker ends with it


def test_a_model_worker_that_dies_leaves_the_decisions_to_this_process(sim):  # noqa: F811
    _start(sim)
    ctl = attach(sim, _model(), guard=GuardConfig(), fraction=1.0, ahead=True)
    while ctl.counters.decisions < 10:
        sim.simulationStep()
    ctl.decider.worker._proc.kill()
    before = ctl.counters.decisions
    for _ in range(100):
        sim.simulationStep()
    assert ctl.counters.decisions > before + 10 and ctl.counters.errors == 0
    assert "gone" in ctl.decider.failure
