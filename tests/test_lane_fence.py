"""The lane fence: yaw rates that take the box across its carriageway's edges are removed."""

import numpy as np
from sumo_helpers import sumo_on

from kigras_sumo.actions import ActionVocab
from kigras_sumo.lane_fence import fence_mask, heading_cap, lateral_drift

W = ActionVocab().yaw_rate_values


def test_drift_is_the_ctra_arc_sideways():
    d = lateral_drift(np.array([0.0, 0.1]), np.array([10.0, 10.0]), np.array([0.0, 0.2]))
    assert d.shape == (2, 2, 3)
    assert np.allclose(d[0, 0], 0.0)  # straight along the lane
    assert np.allclose(d[1, 0], 10.0 * np.sin(0.1) * np.array([0.5, 1.0, 1.5]))
    t = 1.5  # turning left at 0.2 rad/s from parallel: v (1 − cos ωt) / ω
    assert np.isclose(d[0, 1, -1], 10.0 * (1 - np.cos(0.2 * t)) / 0.2)


def test_drift_held_for_one_decision_then_straight_on():
    d = lateral_drift(np.array([0.0]), np.array([10.0]), np.array([0.2]), hold_s=0.5)
    first = 10.0 * (1 - np.cos(0.1)) / 0.2  # the arc for 0.5 s, then 0.1 rad to the lane
    assert np.allclose(d[0, 0], first + 10.0 * np.sin(0.1) * np.array([0.0, 0.5, 1.0]))


def test_a_car_off_centre_may_steer_back_towards_the_edge_it_has_room_to():
    # traced on the freeway (seed 1, 1,912.5 s): 1.27 m left of the rightmost lane's
    # centre, 1.62 m between its right side and the carriageway's edge, heading 0.02 rad
    # right at 18.6 m/s: held for 1.5 s even −0.05 rad/s leaves the road; held for one
    # decision and then straight on it does not
    one = lambda a: np.array([a], dtype=float)  # noqa: E731
    m = fence_mask(one(11.88), one(1.62), one(-0.02), one(0.0), one(18.6), W)[0].numpy()
    assert not m[np.isclose(W, -0.05, atol=0.01)].any()
    assert m[W < -0.2].all()  # a hard right turn still leaves it


def test_the_fence_removes_the_side_with_no_room_and_never_everything():
    one = lambda a: np.array([a], dtype=float)  # noqa: E731
    m = fence_mask(one(0.2), one(3.0), one(0.0), one(0.0), one(12.0), W)[0].numpy()
    assert m[W > 0.1].all() and not m[(W <= 0.0) & (W > -0.2)].any()  # no room on the left
    assert m[W < -0.5].all()  # 3 m on the right: a hard right turn leaves it too
    free = fence_mask(one(np.inf), one(np.inf), one(0.0), one(0.0), one(12.0), W)[0].numpy()
    assert not free[np.abs(W) < 0.3].any()  # no fence: only the heading cap
    # beyond the left edge already and heading out: only the least-violating remain
    out = fence_mask(one(-1.0), one(3.0), one(0.2), one(0.0), one(12.0), W)[0].numpy()
    assert not out.all() and W[~out].max() < 0.0


def test_the_heading_cap_limits_sideways_speed_and_allows_turning_back_and_bends():
    one = lambda a: np.array([a], dtype=float)  # noqa: E731
    fast = heading_cap(one(0.0), one(0.0), one(20.0), W)[0].numpy()
    cap = np.arcsin(2.0 / 20.0) / 0.5  # 2 m/s across at 20 m/s, reached within 0.5 s
    assert not fast[np.abs(W) < cap - 0.03].any() and fast[np.abs(W) > cap + 0.03].all()
    slow = heading_cap(one(0.0), one(0.0), one(2.0), W)[0].numpy()  # 15° at most
    assert not slow[np.abs(W) < np.radians(15.0) / 0.5 - 0.03].any()
    turned = heading_cap(one(0.3), one(0.0), one(20.0), W)[0].numpy()  # beyond the cap
    assert turned[W >= 0.0].all() and not turned[(W < 0.0) & (W > -1.2)].any()
    bend = heading_cap(one(0.0), one(1 / 50.0), one(20.0), W)[0].numpy()  # R 50 m left
    assert not bend[np.abs(W - 20.0 / 50.0) < 0.1].any()  # following the bend stays open


def test_lateral_room_reads_the_carriageway_from_sumo():
    from kigras_sumo.sumo.world import lateral_room

    with sumo_on("arterial") as (sim, _):
        # J0J1: a sidewalk (lane 0, 2 m) and two 3.2 m lanes
        sim.route.add("r", ["J0J1"])
        sim.vehicle.add("car", "r", departPos="50", departSpeed="0", departLane="2")
        sim.simulationStep()
        left, right, rel, curv = lateral_room(sim, "car", 1.8, {})
        assert np.allclose((left, right, rel, curv), (0.7, 3.2 + 0.7, 0.0, 0.0))  # no sidewalk
        x, y = sim.vehicle.getPosition("car")
        sim.vehicle.moveToXY("car", "", -1, x, y + 1.0, 100.0, keepRoute=2)  # left, turned right
        sim.simulationStep()
        left, right, rel, curv = lateral_room(sim, "car", 1.8, {})
        assert np.allclose((left, right, rel, curv), (-0.3, 4.9, -np.radians(10.0), 0.0))
