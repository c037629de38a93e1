"""A run's totals on real libsumo: each collision with a learned car is listed, once."""

import numpy as np
from sumo_helpers import fixed_policy, sumo_on, two_cars

from kigras_sumo.sumo.controller import attach
from kigras_sumo.sumo.stats import RunStats, collision_kinds


def _flat_out(u: np.ndarray) -> np.ndarray:
    """Logits of a driver who always accelerates hardest and never steers."""
    return 10.0 * u[:, 0] - 10.0 * np.abs(u[:, 1])


def test_a_learned_car_driving_into_a_stopped_one_is_listed_once():
    with sumo_on("freeway") as (sim, controllers):
        two_cars(sim, ("stopped", 0, 300.0, 0.0), ("kig", 0, 150.0, 20.0))
        ctl = attach(sim, fixed_policy(_flat_out), ids="^kig$", shadow=False)
        controllers.append(ctl)
        stats = RunStats()
        for _ in range(150):
            sim.simulationStep()
            stats.update(sim, ctl)
        s = stats.summary(dict(ctl.counters.releases))
    assert ctl.counters.takeovers == 1
    events = s["collision_events"]
    assert s["collisions_driven"] == len(events) == 1  # it stays on it: counted once
    e = events[0]
    assert {e["collider"], e["victim"]} == {"kig", "stopped"}
    assert e["collider_is"] == "L" and e["victim_is"] == "S"
    assert e["collider_speed"] > 10.0 and e["victim_speed"] == 0.0
    assert e["lane"].startswith("AB_") and 1.0 < e["t"] < 15.0
    lane, lateral = e["victim_place"]
    assert lane == e["lane"] and abs(lateral) < 0.1  # the stopped car on its lane's centre
    assert e["collider_place"][0].startswith("AB_")  # moved onto the stopped car, the
    # learned one is mapped by SUMO to the next lane (AB_1, 1.5 m right of its centre)
    assert collision_kinds(events) == {f"{e['type']}:L->S": 1}


def test_collision_kinds_count_most_first():
    e = [{"type": t, "collider_is": a, "victim_is": b}
         for t, a, b in [("junction", "S", "L"), ("collision", "L", "S"), ("junction", "S", "L")]]
    assert list(collision_kinds(e).items()) == [("junction:S->L", 2), ("collision:L->S", 1)]
