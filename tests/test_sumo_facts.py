"""Facts about SUMO 1.28 the controller is built around, measured on the real libsumo (a
test fails when a SUMO release changes them)."""

from sumo_helpers import follower_sees


def test_sumo_does_not_see_a_moved_car_reaching_into_the_next_lane():
    # reaching 0.7 m into the next lane (3.2 m lanes, 1.8 m wide, 1.4 m off centre):
    # driven by SUMO, the car behind in that lane has it as its leader and brakes; placed
    # by moveToXY, SUMO keeps it on the lane of its front bumper only (no shadow lane) and
    # the car behind keeps its speed — a learned car off its lane's centre is invisible to
    # SUMO's cars in the next lane until its front bumper crosses the line (steering
    # back is the learned car's job: the guard's gap acceptance and the lane fence)
    seen, speed = follower_sees(1.4, remote=False)
    assert seen and speed < 22.0
    seen, speed = follower_sees(1.4, remote=True)
    assert not seen and speed > 26.0
