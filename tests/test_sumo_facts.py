"""Facts about SUMO 1.28 the controller is built around, measured on the real libsumo (a
test fails when a SUMO release changes them)."""

from sumo_helpers import sumo_on


def _follower_sees(offset_m: float, remote: bool) -> tuple[bool, float]:
    """A car 100 m behind, in the next lane at 25 m/s, and one ahead in lane 0 at 15 m/s
    placed ``offset_m`` left of its lane's centre — by ``moveToXY`` (``remote``) or by
    SUMO's own sublane model — for 7.5 s (both still on the first edge): whether the
    follower ever has it as its leader, and the follower's speed at the end (m/s)."""
    with sumo_on("freeway", "--lateral-resolution", "0.8") as (sim, _):
        sim.route.add("r", ["AB", "BC", "CD"])
        sim.vehicle.add("ahead", "r", departLane="0", departPos="600", departSpeed="15")
        sim.vehicle.add("behind", "r", departLane="1", departPos="500", departSpeed="25")
        sim.simulationStep()
        sim.vehicle.setSpeedMode("ahead", 0)
        sim.vehicle.setLaneChangeMode("ahead", 0)
        sim.vehicle.setSpeed("ahead", 15.0)
        sim.vehicle.setLaneChangeMode("behind", 0)
        x, y = sim.vehicle.getPosition("ahead")
        seen = False
        for step in range(75):
            if remote:
                x += 1.5
                sim.vehicle.moveToXY("ahead", "", -1, x, y + offset_m, 90.0, keepRoute=2)
            elif step < 30:
                lateral = sim.vehicle.getLateralLanePosition("ahead")
                sim.vehicle.changeSublane("ahead", offset_m - lateral)
            sim.simulationStep()
            leader = sim.vehicle.getLeader("behind", 100.0)
            seen |= leader is not None and leader[0] == "ahead"
        return seen, sim.vehicle.getSpeed("behind")


def test_sumo_does_not_see_a_moved_car_reaching_into_the_next_lane():
    # reaching 0.7 m into the next lane (3.2 m lanes, 1.8 m wide, 1.4 m off centre):
    # driven by SUMO, the car behind in that lane has it as its leader and brakes; placed
    # by moveToXY, SUMO keeps it on the lane of its front bumper only (no shadow lane) and
    # the car behind keeps its speed — a learned car off its lane's centre is invisible to
    # SUMO's cars in the next lane until its front bumper crosses the line (steering
    # back is the learned car's job: the guard's gap acceptance and the lane fence)
    seen, speed = _follower_sees(1.4, remote=False)
    assert seen and speed < 22.0
    seen, speed = _follower_sees(1.4, remote=True)
    assert not seen and speed > 26.0
