"""Steering clear (side guard): boxes beside, gap acceptance behind; and route keeping
checks only the route known ahead."""

import math
from dataclasses import replace

import numpy as np
import pytest
import torch
from synthetic import three_lane_scene

from kigras_sumo.actions import ActionVocab
from kigras_sumo.data.carfollowing import LANE_WIDTH, FollowingPair, pair_scene
from kigras_sumo.guard import GuardConfig
from kigras_sumo.route_guard import route_violation
from kigras_sumo.side_guard import _boxes_meet, steering_conflicts
from kigras_sumo.tokens import StaticMap, WorldState, build_tokens
from kigras_sumo.types import AgentType

VOCAB = ActionVocab()
W = VOCAB.yaw_rate_values
CFG = GuardConfig()
STRAIGHT = int(np.abs(W).argmin())


def _tokens(cars: list[tuple[float, float, float, float]]):
    """Tokens of car 0 on the straight three-lane road (:func:`synthetic.three_lane_scene`)."""
    return three_lane_scene(cars)[1]


def _conflicts(cars) -> np.ndarray:
    return steering_conflicts(_tokens(cars), W, CFG.steer_margin_m)[0].numpy()


def test_a_car_beside_masks_the_yaw_rates_that_drift_into_it_and_not_straight_on():
    hit = _conflicts([(0.0, 0.0, 0.0, 10.0), (0.0, LANE_WIDTH, 0.0, 10.0)])
    assert not hit[STRAIGHT]
    assert hit[W > 0.5].all() and not hit[W < 0].any()  # left, where it is, only


def test_a_faster_car_coming_from_behind_in_the_next_lane_keeps_the_car_in_its_lane():
    fast = _conflicts([(0.0, 0.0, 0.0, 10.0), (-20.0, LANE_WIDTH, 0.0, 20.0)])
    slow = _conflicts([(0.0, 0.0, 0.0, 10.0), (-12.0, LANE_WIDTH, 0.0, 5.0)])
    assert not fast[STRAIGHT] and fast[(W > 0.2) & (W < 0.6)].all()  # no cutting in
    assert not slow[(W > 0.0) & (W < 0.6)].any()  # a slower one leaves the gap open
    alone = _conflicts([(0.0, 0.0, 0.0, 10.0)])
    assert not alone.any()


def test_a_car_angled_into_the_next_lane_in_front_of_a_faster_one_steers_back():
    cars = [(0.0, 1.0, np.radians(10.0), 15.0), (-10.0, LANE_WIDTH, 0.0, 25.0)]
    hit = _conflicts(cars)
    assert hit[STRAIGHT] and hit[W > 0].all()  # straight on crosses into its way
    assert not hit[W < -0.2].all()  # steering back right stays open


def test_no_lane_change_into_the_next_lane_close_behind_a_slower_car():
    slow = _conflicts([(0.0, 0.0, 0.0, 20.0), (12.0, LANE_WIDTH, 0.0, 10.0)])
    fast = _conflicts([(0.0, 0.0, 0.0, 20.0), (20.0, LANE_WIDTH, 0.0, 25.0)])
    far = _conflicts([(0.0, 0.0, 0.0, 20.0), (90.0, LANE_WIDTH, 0.0, 10.0)])
    left = (W > 0.2) & (W < 0.6)  # into the next lane within the 2 s looked ahead
    assert slow[left].all() and not slow[STRAIGHT] and not slow[W < 0].any()
    assert not fast[left].any() and not far[left].any()


def test_a_car_angled_into_the_next_lane_behind_a_slower_one_steers_back():
    cars = [(0.0, 0.5, np.radians(4.0), 20.0), (14.0, LANE_WIDTH, 0.0, 8.0)]
    hit = _conflicts(cars)
    assert hit[STRAIGHT] and hit[W > 0].all()
    assert not hit[W < -0.2].all()


def test_a_car_reaching_into_the_next_lane_steers_out_of_a_faster_ones_way():
    """Its centre 2.2 m left of its lane's, 0.3 m of its width in the next lane: a faster
    car coming along that lane overlaps it by less than half its width — steer right (SUMO's
    car would not see it, its centre being on the other lane)."""
    hit = _conflicts([(0.0, 2.2, 0.0, 15.0), (-15.0, LANE_WIDTH, 0.0, 25.0)])
    assert hit[STRAIGHT] and hit[W > 0].all()
    assert not hit[W < -0.2].all()
    slow = _conflicts([(0.0, 2.2, 0.0, 15.0), (-15.0, LANE_WIDTH, 0.0, 15.0)])
    assert not slow[STRAIGHT]  # one that keeps its distance leaves it alone


def test_a_car_straight_behind_masks_nothing_steering_cannot_fix_a_rear_end():
    hit = _conflicts([(0.0, 0.0, 0.0, 5.0), (-8.0, 0.0, 0.0, 20.0)])
    assert not hit.any()


def test_route_keeping_leaves_checkpoints_beyond_the_route_known_ahead_unchecked():
    ts = _tokens([(0.0, 0.0, 0.0, 20.0)])
    ahead = ts.map_vectors[..., 2] > 15.0  # the pieces ahead stop at 15 m, those behind not
    cut = replace(ts, vector_mask=ts.vector_mask & ~ahead)
    viol, _ = route_violation(cut, W, CFG.route_margin_m, CFG.route_heading_deg,
                              CFG.route_horizon_s)
    assert viol[0, STRAIGHT] == 0.0  # at 20 m/s it passes the last piece in 0.75 s
    assert (viol[0, (np.abs(W) > 0.45) & (np.abs(W) < 0.6)] > 0).all()  # leaving the lane
    # before the last piece (at the 0.5 s checkpoint) still counts


def test_squeezed_between_two_faster_cars_the_least_conflicting_yaw_rates_stay_open():
    """Every yaw rate conflicts with one of them; the rule keeps those with the fewest
    conflicts (parallel to the lane) instead of giving up and leaving all open."""
    both = [(-3.0, 2.3, 0.0, 24.0), (-3.0, -2.3, 0.0, 24.0)]
    hit = _conflicts([(0.0, 0.0, 0.0, 20.0), *both])
    assert not hit[STRAIGHT] and hit.sum() == len(W) - 1
    angled = _conflicts([(0.0, 0.0, np.radians(3.0), 20.0), *both])  # heading 3° left
    assert 0 < (~angled).sum() <= 3 and W[~angled].max() < 0.0  # turning back to parallel


def test_steering_clear_chooses_among_the_yaw_rates_the_fence_leaves():
    """Steering out of a faster car's way needs a sharper right turn than the heading cap
    allows at 13.4 m/s: the guard keeps the gentlest rightward yaw rates the fence leaves
    open, not every yaw rate the fence leaves (which let the car drift on into the lane)."""
    import torch

    from kigras_sumo.guard import guard_rows

    ts = _tokens([(0.0, 2.2, 0.0, 13.4), (-20.0, LANE_WIDTH, 0.0, 26.0)])
    one = lambda x: np.array([x], dtype=np.float64)  # noqa: E731
    fence = (one(np.inf), one(np.inf), one(0.0), one(0.0))  # no edges: the heading cap only
    logits, _ = guard_rows(torch.zeros(1, len(VOCAB)), ts, CFG, VOCAB, fence=fence)
    open_yaw = W[~torch.isinf(logits[0]).reshape(VOCAB.num_accel, -1).all(0).numpy()]
    side = _conflicts([(0.0, 2.2, 0.0, 13.4), (-20.0, LANE_WIDTH, 0.0, 26.0)])
    assert W[~side].max() < -0.3  # what steering clear alone would leave: beyond the cap
    assert len(open_yaw) and open_yaw.max() < 0.0  # to the right only


def _meet(b_xy, heading_a, heading_b, size_a, size_b, margin):
    half = lambda size: tuple(torch.tensor(0.5 * x) for x in size)  # noqa: E731
    return bool(_boxes_meet(torch.tensor(b_xy), torch.tensor(heading_a),
                            torch.tensor(heading_b), half(size_a), half(size_b), margin))


@pytest.mark.parametrize(("margin", "meets"), [(0.25, True), (0.15, False)])
def test_boxes_side_by_side_meet_within_the_margin(margin, meets):
    # centres 2.0 m apart sideways, 1.8 m wide each: 0.2 m between them
    assert _meet([1.0, 2.0], 0.0, 0.0, (4.5, 1.8), (4.5, 1.8), margin) is meets


def test_a_corner_at_an_angle_meets():
    # traced on the freeway (seed 3, 1,491 s): a 5.5 × 2.0 m van angled 7° towards a
    # 4.6 × 1.8 m car 5.0 m ahead and 2.27 m beside; the van's front-left corner lies
    # 0.09 m behind the car's rear-right corner — three circles of half the width each
    # put them 0.67 m apart
    van, car = (5.5, 2.0), (4.6, 1.8)
    assert _meet([5.0, 2.27], math.radians(7.0), 0.0, van, car, 0.2)
    assert not _meet([5.0, 2.27], math.radians(7.0), 0.0, van, car, 0.0)
    assert not _meet([5.0, 2.27], 0.0, 0.0, van, car, 0.2)  # parallel: 0.37 m sideways


def test_a_box_across_the_road_ahead_meets_only_when_close():
    # a car crossing at 90°, 4.6 m long: its side is 0.9 m from its centre along x
    car = (4.6, 1.8)
    assert _meet([3.2, 0.0], 0.0, math.pi / 2, car, car, 0.1)  # 3.2 − 2.3 − 0.9 = 0.0
    assert not _meet([3.5, 0.0], 0.0, math.pi / 2, car, car, 0.1)  # 0.3 m apart
    assert _meet([3.5, 0.0], 0.0, -math.pi / 2, car, car, 0.35)  # either way across


def test_a_box_out_of_reach_counts_nothing():
    # the target at 2 m/s looks 38 m around it; a car 45 m behind in the next lane at
    # 35 m/s would be beside it within FOLLOWER_S — out of reach (here the only box, so
    # it fills the padding column of the nearest boxes), it counts nothing
    from kigras_sumo.side_guard import steering_counts

    far = _tokens([(0.0, 0.0, 0.0, 2.0), (-45.0, LANE_WIDTH, 0.0, 35.0)])
    alone = _tokens([(0.0, 0.0, 0.0, 2.0)])
    counts = steering_counts(far, W, CFG.steer_margin_m)
    assert torch.equal(counts, steering_counts(alone, W, CFG.steer_margin_m))


def test_a_car_behind_one_metre_aside_counts_as_beside_a_van_too():
    # traced (freeway, seed 22, 1,089.7 s): a learned van (2.0 m wide) sat 1.5 m off its
    # lane's centre; a SUMO car 1.0 m to its side behind, 4.8 m/s faster, counted as
    # straight behind (within the van's half width) — no yaw rate conflicted, and it hit
    from kigras_sumo.side_guard import steering_counts

    scene = pair_scene(FollowingPair("p", np.zeros(3), np.zeros(3), np.full(3, 500.0),
                                     np.zeros(3), 4.5, 1.8, 4.5, 1.8))
    for width, length in ((1.8, 4.6), (2.0, 5.5)):
        world = WorldState(xy=np.array([[0.0, 0.0], [-9.0, 1.0]]), yaw=np.zeros(2),
                           speed=np.array([11.8, 16.6]), length=np.array([length, 4.6]),
                           width=np.array([width, 1.8]),
                           agent_type=np.full(2, AgentType.VEHICLE, np.int8),
                           valid=np.ones(2, bool))
        ts = build_tokens(world, np.array([0]), StaticMap.build(scene.roadmap),
                          scene.signals[:, 0], np.ones((1, 3), bool))
        count = steering_counts(ts, W, CFG.steer_margin_m)[0].numpy()
        assert count[STRAIGHT] > count.min() and count[W > 0.1].min() > count.min()
        assert count[W < -0.1].min() == count.min()  # steering back, away from it
