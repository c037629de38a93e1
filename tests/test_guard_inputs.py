"""What the guard learns from SUMO beyond the tokens: the lane lines SUMO's drivers
coming from behind cannot see a learned car over (real libsumo on the shipped freeway)."""

import numpy as np
import pytest
from sumo_helpers import sumo_on

from kigras_sumo.sumo.guard_inputs import blind_sides


def _rooms(offset_m: float, behind_speed: float, learned_behind: bool = False):
    """The fence's room (left, right) of a car 1.8 m wide in lane 0 at 15 m/s, placed by
    moveToXY ``offset_m`` left of its lane's centre, with a car 25 m behind in lane 1 at
    ``behind_speed``; the fence itself open (inf) on both sides."""
    with sumo_on("freeway", "--lateral-resolution", "0.8") as (sim, _):
        sim.route.add("r", ["AB", "BC", "CD"])
        sim.vehicle.add("ahead", "r", departLane="0", departPos="300", departSpeed="15")
        sim.vehicle.add("behind", "r", departLane="1", departPos="270",
                        departSpeed=str(behind_speed))
        sim.simulationStep()
        for car, speed in (("ahead", 15.0), ("behind", behind_speed)):
            sim.vehicle.setSpeedMode(car, 0)
            sim.vehicle.setLaneChangeMode(car, 0)
            sim.vehicle.setSpeed(car, speed)
        x, y = sim.vehicle.getPosition("ahead")
        sim.vehicle.moveToXY("ahead", "", -1, x + 1.5, y + offset_m, 90.0, keepRoute=2)
        sim.simulationStep()
        assert sim.vehicle.getLaneID("ahead") == "AB_0"
        learned = {"ahead", "behind"} if learned_behind else {"ahead"}
        inf = np.full(1, np.inf)
        fence = (inf, inf, np.zeros(1), np.zeros(1))
        left, right, _, _ = blind_sides(sim, ["ahead"], [1.8], fence, learned,
                                        sim.vehicle.getSpeed, {})
        return float(left[0]), float(right[0])


def test_over_the_line_in_front_of_a_faster_sumo_car_the_fence_moves_to_the_line():
    left, right = _rooms(1.4, 25.0)  # 3.2-m lanes: 1.6 − 1.4 − 0.9 m to the line
    assert left == pytest.approx(-0.7, abs=0.05) and right == np.inf


def test_the_fence_stays_where_the_car_is_clear_of_the_line_or_nobody_closes():
    assert _rooms(0.0, 25.0) == (np.inf, np.inf)  # 0.7 m from the line
    assert _rooms(1.4, 12.0) == (np.inf, np.inf)  # the car behind is slower
    assert _rooms(1.4, 25.0, learned_behind=True) == (np.inf, np.inf)  # it sees the box
