"""Junction crossings by SUMO: a learned car is handed over before each conflict and taken
over again behind it (real libsumo on the shipped networks)."""

import numpy as np
import pytest
from sumo_helpers import fixed_policy, netconvert, sumo_on

from kigras_sumo.guard import GuardConfig
from kigras_sumo.sampling import SamplingConfig
from kigras_sumo.sumo.handoff import (
    FORK_M,
    RETAKE_LATERAL_M,
    conflict_ahead,
    handed_on,
    handoff_distance,
    may_take_over,
)

GREEDY = SamplingConfig(mode="greedy")


def _cruise(accel: float = 0.5):
    """A tiny model whose greedy action is (accel, 0) and which prefers straight on."""
    return fixed_policy(lambda u: -20.0 * np.abs(u[:, 0] - accel) - 50.0 * np.abs(u[:, 1]))


def test_conflict_ahead_is_the_junction_with_foes_zero_inside_and_inf_without():
    with sumo_on("grid3x3") as (sim, _):
        sim.route.add("r", ["A0B0", "B0C0"])
        sim.vehicle.add("car", "r", departPos="20", departSpeed="0")
        sim.simulationStep()
        caches: dict = {}
        left = sim.lane.getLength(sim.vehicle.getLaneID("car")) - sim.vehicle.getLanePosition(
            "car")
        assert abs(conflict_ahead(sim, "car", ("A0B0", "B0C0"), caches) - left) < 1e-6
        assert left < handoff_distance(50.0) and not may_take_over(sim, "car", 50.0, caches)
        assert may_take_over(sim, "car", 0.0, caches)
        for tls in sim.trafficlight.getIDList():
            sim.trafficlight.setProgram(tls, "off")
        for _ in range(300):  # SUMO drives it into junction B0
            sim.simulationStep()
            if sim.vehicle.getLaneID("car").startswith(":"):
                break
        assert conflict_ahead(sim, "car", ("A0B0", "B0C0"), caches) == 0.0
    with sumo_on("freeway") as (sim, _):  # lanes that all go on: nothing to hand over
        sim.route.add("r", ["AB", "BC", "CD"])
        sim.vehicle.add("car", "r", departPos="100", departSpeed="0", departLane="2")
        sim.route.add("weave", ["BC", "CD"])  # BC_0 leads only to the off-ramp
        sim.vehicle.add("wrong", "weave", departPos="100", departSpeed="0", departLane="0")
        sim.vehicle.add("right", "weave", departPos="100", departSpeed="0", departLane="1")
        sim.simulationStep()
        links = sim.vehicle.getNextLinks("car")
        assert links and np.isinf(conflict_ahead(sim, "car", ("AB", "BC"), {}))
        assert conflict_ahead(sim, "wrong", ("BC", "CD"), {}) == 0.0  # SUMO changes lanes
        # BC parts at C (BC_0 to the off-ramp, the rest to CD): a fork, FORK_M before it
        left = sim.lane.getLength("BC_1") - sim.vehicle.getLanePosition("right")
        assert abs(conflict_ahead(sim, "right", ("BC", "CD"), {}) - (left - FORK_M)) < 1e-6
        assert np.isinf(conflict_ahead(sim, "right", ("BC", "CD"), {}, fork_m=0.0))
    assert handoff_distance(0.0) < handoff_distance(10.0)


def _through_the_diverge(fork_m: float | None):
    """A learned car driven from AB along BC (which parts at C) to CD: where it was handed
    to SUMO (edge, lane position) and the controller's counters."""
    from kigras_sumo.sumo.controller import attach

    extra = {} if fork_m is None else {"fork_m": fork_m}
    with sumo_on("freeway") as (sim, controllers):
        sim.route.add("r", ["AB", "BC", "CD"])
        sim.vehicle.add("car", "r", departPos="300", departSpeed="20", departLane="2")
        ctl = attach(sim, _cruise(0.0), ids="car", guard=GuardConfig(), sampling=GREEDY,
                     **extra)
        controllers.append(ctl)
        where = []
        for _ in range(1500):
            driven = "car" in ctl.driven
            sim.simulationStep()
            if driven and "car" in ctl.paused:
                where.append((sim.vehicle.getRoadID("car"), sim.vehicle.getLanePosition("car"),
                              sim.vehicle.getSpeed("car")))
            if ctl.counters.releases:
                break
        return where, ctl.counters


def test_sumo_drives_the_last_stretch_before_a_fork():
    # the merge junction B's internal lane is SUMO's either way (a junction's inside);
    # after it the car is taken over on BC, then handed over FORK_M before the diverge
    # plus the handoff distance; CD, behind it, is its route's last edge: a finished trip
    where, c = _through_the_diverge(None)
    assert [w[0] for w in where] == [":B_1", "BC"] and c.takeovers == 2
    assert c.releases["route_end"] == 1 and sum(c.releases.values()) == 1
    _, pos, speed = where[1]
    start = 756.0 - FORK_M - handoff_distance(speed)  # BC's length: 756 m
    assert start - 5.0 < pos < start + 5.0
    where, c = _through_the_diverge(0.0)  # forks off: the model drives to C's inside
    assert [w[0] for w in where] == [":B_1", ":C_1"] and c.takeovers == 2


def test_a_learned_car_crosses_junctions_under_sumo_and_is_taken_over_between_them():
    from kigras_sumo.sumo.controller import attach

    with sumo_on("grid3x3") as (sim, controllers):
        sim.route.add("r", ["A0B0", "B0C0", "C0C1"])
        sim.vehicle.add("car", "r", departPos="5", departSpeed="10")
        ctl = attach(sim, _cruise(), ids="car", guard=GuardConfig(), sampling=GREEDY)
        controllers.append(ctl)
        inside_driven, driven_steps, collisions, retaken = 0, 0, 0, []
        for _ in range(1200):
            paused = "car" in ctl.paused
            sim.simulationStep()
            collisions += len(sim.simulation.getCollisions())
            if paused and "car" in ctl.driven:  # taken over again behind a junction
                retaken.append((sim.vehicle.getLanePosition("car"), ctl.driven["car"].state[3]))
            if "car" in ctl.driven:
                driven_steps += 1
                inside_driven += sim.vehicle.getLaneID("car").startswith(":")
            if ctl.counters.releases:
                break
        c = ctl.counters
        assert c.driven == 1 and c.takeovers == 2 and c.handoffs == 2  # A0B0, B0C0
        assert dict(c.releases) == {"route_end": 1} and collisions == 0
        assert inside_driven == 0 and driven_steps > 50
        # (on B0C0; C0C1 is the last edge) once its 1 s of history lies behind the junction
        assert len(retaken) == 1 and all(pos >= 0.9 * v * 1.0 for pos, v in retaken)
        assert sim.vehicle.getRoadID("car") == "C0C1" and not ctl.paused


def test_with_junctions_kigras_the_model_drives_through():
    from kigras_sumo.sumo.controller import attach

    with sumo_on("grid3x3") as (sim, controllers):
        for tls in sim.trafficlight.getIDList():
            sim.trafficlight.setProgram(tls, "off")
        sim.route.add("r", ["A0B0", "B0C0"])
        sim.vehicle.add("car", "r", departPos="5", departSpeed="10")
        ctl = attach(sim, _cruise(), ids="car", guard=GuardConfig(), sampling=GREEDY,
                     junctions="kigras")
        controllers.append(ctl)
        inside = 0
        for _ in range(600):
            sim.simulationStep()
            inside += "car" in ctl.driven and sim.vehicle.getLaneID("car").startswith(":")
            if ctl.counters.releases:
                break
        assert ctl.counters.handoffs == 0 and ctl.counters.takeovers == 1 and inside > 0
        assert dict(ctl.counters.releases) == {"route_end": 1}


def test_a_car_is_taken_over_only_settled_on_its_lane_and_off_the_edge_it_was_handed_on():
    with sumo_on("grid3x3", "--lateral-resolution", "0.8") as (sim, _):
        sim.route.add("r", ["A0B0", "B0C0"])
        sim.vehicle.add("centre", "r", departPos="20", departSpeed="0", departLane="0")
        sim.vehicle.add("aside", "r", departPos="60", departSpeed="0", departLane="0")
        sim.simulationStep()
        (x0, y0), (x1, y1) = sim.lane.getShape("A0B0_0")[:2]
        left = np.array([y0 - y1, x1 - x0]) / np.hypot(x1 - x0, y1 - y0)
        x, y = np.array(sim.vehicle.getPosition("aside")) + 0.6 * left
        sim.vehicle.moveToXY("aside", "", -1, x, y, sim.vehicle.getAngle("aside"), keepRoute=2)
        sim.simulationStep()  # (as in a lane change's middle)
        assert abs(sim.vehicle.getLateralLanePosition("aside")) > RETAKE_LATERAL_M
        assert may_take_over(sim, "centre", 0.0, {})
        assert not may_take_over(sim, "aside", 0.0, {})
        assert not may_take_over(sim, "centre", 0.0, {}, handed_on="A0B0")
        sim.vehicle.add("van", "r", departPos="100", departSpeed="0", departLane="0")
        sim.vehicle.setWidth("van", 2.5)  # (3.2-m lanes: 0.35 m each side when centred)
        sim.simulationStep()
        assert may_take_over(sim, "van", 0.0, {})
        x, y = np.array(sim.vehicle.getPosition("van")) + 0.25 * left
        sim.vehicle.moveToXY("van", "", -1, x, y, sim.vehicle.getAngle("van"), keepRoute=2)
        sim.simulationStep()  # 0.25 m off: 0.10 m from the lane's edge, inside the fence's margin
        assert abs(sim.vehicle.getLateralLanePosition("van")) < RETAKE_LATERAL_M
        assert not may_take_over(sim, "van", 0.0, {})
        sim.vehicle.add("turned", "r", departPos="140", departSpeed="0", departLane="0")
        sim.simulationStep()
        assert may_take_over(sim, "turned", 0.0, {})
        x, y = sim.vehicle.getPosition("turned")
        sim.vehicle.moveToXY("turned", "", -1, x, y, sim.vehicle.getAngle("turned") - 10.0,
                             keepRoute=2)  # on its lane's centre, 10° to it (a turn's end)
        sim.simulationStep()
        assert abs(sim.vehicle.getLateralLanePosition("turned")) < 0.05
        assert not may_take_over(sim, "turned", 0.0, {})
        caches: dict = {}
        lane = sim.vehicle.getLaneID("centre")
        conflict_ahead(sim, "centre", ("A0B0", "B0C0"), caches)  # (reads what ends the lane)
        assert handed_on(caches, lane, ("A0B0", "B0C0")) == "A0B0"


def test_a_car_handed_over_and_slowed_before_a_junction_stays_with_sumo_to_it():
    # the handoff distance shrinks with the speed: a car SUMO brakes behind a queue was
    # taken back 34 m before the junction, at 3 m/s (traced on the arterial, twenty-eighth
    # session; this test took it back so too)
    from kigras_sumo.sumo.controller import attach

    with sumo_on("grid3x3") as (sim, controllers):
        sim.route.add("r", ["A0B0", "B0C0", "C0C1"])
        end = sim.lane.getLength("A0B0_0")
        for lane in (0, 1):  # the queue's tail in both lanes, 25 m before B0
            sim.vehicle.add(f"queue{lane}", "r", departPos=str(end - 25.0), departSpeed="0",
                            departLane=str(lane))
            sim.vehicle.setSpeed(f"queue{lane}", 0.0)
        sim.vehicle.add("car", "r", departPos="5", departSpeed="12", departLane="0")
        ctl = attach(sim, _cruise(), ids="car", guard=GuardConfig(), sampling=GREEDY)
        controllers.append(ctl)
        handed, retaken = None, 0
        for _ in range(250):
            paused = "car" in ctl.paused
            sim.simulationStep()
            if handed is None and paused:
                handed = (sim.vehicle.getRoadID("car"), sim.vehicle.getSpeed("car"))
            retaken += paused and "car" in ctl.driven
        assert handed[0] == "A0B0" and handed[1] > 10.0 and ctl.counters.handoffs == 1
        left = end - sim.vehicle.getLanePosition("car")
        assert sim.vehicle.getSpeed("car") < 0.1 and left > handoff_distance(0.0) + 10.0
        assert retaken == 0 and "car" in ctl.paused  # (the old rule: taken back here)


def _bend_network(folder):
    """Two 2-lane edges meeting at a 90° bend with no foes, as netconvert builds it by
    default: the inner lane's internal lane turns within 2.6 m (radius ~1.6 m)."""
    return netconvert(folder, '<node id="A" x="0" y="0"/><node id="B" x="150" y="0"/>'
                              '<node id="C" x="150" y="150"/>',
                      '<edge id="AB" from="A" to="B" numLanes="2" speed="16"/>'
                      '<edge id="BC" from="B" to="C" numLanes="2" speed="16"/>', name="bend")


def test_turn_radius_of_a_polyline():
    from kigras_sumo.sumo.handoff import turn_radius

    arc = np.linspace(0.0, np.pi / 2, 20)
    quarter = np.stack([10.0 * np.sin(arc), 10.0 - 10.0 * np.cos(arc)], -1)  # radius 10 …
    lead = np.array([[-5.0, 0.0], *quarter, [10.0, 15.0]])  # … with straight ends, as used
    assert turn_radius(lead, 10.0 * np.pi / 2) == pytest.approx(10.0, rel=1e-6)
    assert turn_radius(np.array([[0.0, 0.0], [5.0, 0.1], [10.0, 0.0]]), 10.0) == np.inf


def test_a_bend_tighter_than_a_learned_car_can_turn_is_sumos(tmp_path):
    """The inner lane's link has no foes, but the guard's 4.5-m turn radius cannot follow
    it: the car is handed to SUMO before it (without: it left the road there)."""
    import libsumo as sim

    from kigras_sumo.sumo.controller import attach
    from kigras_sumo.sumo.run import COLLISIONS

    sim.start(["sumo", "-n", str(_bend_network(tmp_path)), "--step-length", "0.1",
               "--no-step-log", "true", "--no-warnings", "true", *COLLISIONS])
    try:
        sim.route.add("r", ["AB", "BC"])
        sim.vehicle.add("inner", "r", departLane="1", departPos="5", departSpeed="10")
        sim.vehicle.add("outer", "r", departLane="0", departPos="5", departSpeed="10")
        ctl = attach(sim, _cruise(), fraction=1.0, guard=GuardConfig(), sampling=GREEDY)
        handed_on = {}  # car → the lane it was handed to SUMO on
        for _ in range(300):
            sim.simulationStep()
            for vid in set(ctl.paused) - set(handed_on):
                handed_on[vid] = sim.vehicle.getLaneID(vid)
        c = ctl.counters
        # the inner car before its bend; the outer (radius 4.9 m) drove into the junction
        assert handed_on["inner"] == "AB_1" and handed_on["outer"].startswith(":B_")
        assert dict(c.releases) == {"route_end": 2} and c.errors == 0
        ctl.detach()
    finally:
        sim.simulationStep()
        sim.close()


def test_a_car_with_a_stop_on_its_route_is_sumos_for_the_stop(tmp_path):
    """SUMO serves the stop (a bus stop, parking): the car is handed over before it and
    taken over again behind it; never marked stopped while the model moves it."""
    import libsumo as sim

    from kigras_sumo.sumo.controller import attach
    from kigras_sumo.sumo.run import COLLISIONS

    sim.start(["sumo", "-n", str(_bend_network(tmp_path)), "--step-length", "0.1",
               "--no-step-log", "true", "--no-warnings", "true", *COLLISIONS])
    try:
        sim.route.add("r", ["AB", "BC"])
        sim.vehicle.add("bus", "r", departLane="0", departPos="5", departSpeed="10")
        sim.vehicle.setStop("bus", "AB", pos=110.0, laneIndex=0, duration=5.0)
        ctl = attach(sim, _cruise(), ids="bus", guard=GuardConfig(), sampling=GREEDY)
        stopped_driven = stopped_sumo = 0
        handed_at = None  # where on AB the car was first handed to SUMO, m
        for _ in range(400):
            sim.simulationStep()
            if "bus" not in sim.vehicle.getIDList():
                break
            if handed_at is None and "bus" in ctl.paused:
                handed_at = sim.vehicle.getLanePosition("bus")
            stopped = sim.vehicle.isStopped("bus")
            stopped_driven += stopped and "bus" in ctl.driven
            stopped_sumo += stopped and "bus" not in ctl.driven
        assert stopped_driven == 0 and stopped_sumo >= 45  # its 5 s at the stop, SUMO's
        assert handed_at < 110.0 - 15.0 and ctl.counters.errors == 0  # 15 m + 3 s before
        ctl.detach()
    finally:
        sim.simulationStep()
        sim.close()
