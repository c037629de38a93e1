"""The shadow lane the plugin stands in for: SUMO's followers brake for a learned (moved)
car reaching into their lane from the next — real libsumo, the shipped freeway."""

from sumo_helpers import follower_sees

from kigras_sumo.sumo.shadow import follow_caps, hold_caps, reaching_sides


def _shadow_each_decision(learned: set[str], log: list):
    """An ``each_step`` for :func:`follower_sees`: every 0.5 s, the shadow of the car
    "ahead" (15 m/s, 1.8 m wide), as the controller runs it; ``log`` gets the sides and
    caps of each round."""
    steps = [0]

    def each_step(sim) -> None:
        if steps[0] % 5 == 0:
            sides = reaching_sides(sim, ["ahead"], [1.8], {})
            caps = follow_caps(sim, sides, lambda _: 15.0, learned)
            hold_caps(sim, caps, 0.5)
            log.append((sides, caps))
        steps[0] += 1
    return each_step


def test_a_sumo_follower_brakes_for_a_moved_car_reaching_into_its_lane():
    # 1.4 m off centre: the box 0.7 m over the line (3.2-m lanes). Without the shadow the
    # follower keeps 27 m/s and closes to 9 m (test_sumo_facts); with it, like SUMO's
    # own sublane model, it brakes and follows
    log: list = []
    _, speed = follower_sees(1.4, remote=True, each_step=_shadow_each_decision({"ahead"}, log))
    assert speed < 21.0
    assert all(sides == [("ahead", 1)] for sides, _ in log[1:])  # after the first move
    assert any(caps.get("behind", 99.0) < 25.0 for _, caps in log)


def test_the_follower_is_let_go_once_the_car_is_back_in_its_lane():
    # 4 s over the line, then back on its lane's centre: slowDown holds only until the
    # next decision, and the follower speeds up again (24.6 m/s at 4 s, 27.3 m/s at 10 s)
    log: list = []
    _, speed = follower_sees(lambda step: 1.4 if step < 40 else 0.0, remote=True,
                             each_step=_shadow_each_decision({"ahead"}, log), steps=100)
    assert any(caps for _, caps in log[:8]) and not any(caps for _, caps in log[9:])
    assert speed > 27.0


def test_a_car_inside_its_lane_casts_no_shadow():
    # 0.4 m off centre: its side 0.5 m inside the line, more than the 0.2-m margin
    log: list = []
    _, speed = follower_sees(0.4, remote=True, each_step=_shadow_each_decision({"ahead"}, log))
    assert all(not sides and not caps for sides, caps in log)
    assert speed > 26.0


def test_learned_followers_are_left_to_the_guard():
    # the follower counted as learned: no cap from the shadow (it sees the box in its tokens)
    log: list = []
    _, speed = follower_sees(1.4, remote=True,
                             each_step=_shadow_each_decision({"ahead", "behind"}, log))
    assert all(not caps for _, caps in log) and any(sides for sides, _ in log)
    assert speed > 26.0
