"""tools/trace_guard.py on a real libsumo run: it records the decisions of a learned car
(it broke silently when the controller's calls changed: every decision then failed)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
from trace_guard import trace_guard  # noqa: E402
from trace_releases import start_scenario  # noqa: E402


def _first_driven(scenario: str, seed: int) -> tuple[str, float]:
    """A car the guarded controller drives in ``scenario`` and when (s)."""
    import kigras_sumo.sumo.controller as controller
    from kigras_sumo.guard import GuardConfig

    sim = start_scenario(scenario, seed, 0.8)
    ctl = controller.attach(sim, guard=GuardConfig(), fraction=0.5, seed=seed)
    try:
        while not ctl.driven and sim.simulation.getTime() < 60.0:
            sim.simulationStep()
        return next(iter(ctl.driven)), sim.simulation.getTime()
    finally:
        ctl.detach()
        sim.close()


def test_trace_guard_records_a_driven_cars_decisions():
    vid, t = _first_driven("intersection", 0)
    rows = trace_guard("intersection", [vid], t, t + 1.5, 0, 0.5, 0.8)
    assert len(rows) >= 2 and all(r["vid"] == vid for r in rows)
    assert all("open" in r and "action" in r and "looked" in r for r in rows)


def test_trace_guard_records_them_with_the_model_a_round_ahead():
    vid, t = _first_driven("intersection", 0)
    rows = trace_guard("intersection", [vid], t, t + 1.5, 0, 0.5, 0.8, ahead=True)
    assert len(rows) >= 2 and all("open" in r and "action" in r for r in rows)
