"""The guard's wider view (far_view): which boxes beyond the tokens it adds, and that the
steering rule's gap acceptance reads them."""

import numpy as np
from synthetic import three_lane_scene

from kigras_sumo.actions import ActionVocab
from kigras_sumo.data.carfollowing import LANE_WIDTH
from kigras_sumo.far_view import far_boxes, with_far
from kigras_sumo.guard import GuardConfig
from kigras_sumo.side_guard import steering_conflicts

W = ActionVocab().yaw_rate_values
STRAIGHT = int(np.abs(W).argmin())
MARGIN = GuardConfig().steer_margin_m


def _scene(cars):
    return three_lane_scene(cars)


def test_it_adds_the_much_slower_boxes_ahead_and_much_faster_behind_beyond_the_tokens():
    world, ts = _scene([
        (200.0, 0.0, 0.0, 30.0),  # 0: the target
        (230.0, 0.0, 0.0, 30.0),  # 1: 30 m ahead, in its tokens already
        (290.0, LANE_WIDTH, 0.0, 11.0),  # 2: 90 m ahead in the next lane: added
        (280.0, 20.0, 0.0, 11.0),  # 3: 20 m aside: not
        (115.0, -LANE_WIDTH, 0.0, 45.0),  # 4: 85 m behind, 15 m/s faster: added
        (120.0, LANE_WIDTH, 0.0, 20.0),  # 5: 80 m behind, slower: not
        (270.0, 0.0, np.pi, 30.0),  # 6: oncoming: not
        (330.0, 0.0, 0.0, 11.0),  # 7: 130 m ahead, beyond the radius: not
        (260.0, -LANE_WIDTH, 0.0, 15.0),  # 8: 60 m ahead: added, nearest first
        (255.0, LANE_WIDTH, 0.0, 25.0),  # 9: 55 m ahead, only 5 m/s slower: not
        (125.0, 0.0, 0.0, 35.0),  # 10: 75 m behind, only 5 m/s faster: not
    ])
    assert set(ts.agent_index[0][ts.agent_mask[0]]) == {0, 1}
    idx, mask = far_boxes(world, np.array([0]), ts.agent_index)
    assert list(idx[0][mask[0]]) == [8, 4, 2]
    view = with_far(ts, world, np.array([0]))
    assert view.agent_mask.shape == (1, ts.agent_mask.shape[1] + mask.shape[1])
    assert list(view.agent_index[0][view.agent_mask[0]]) == [0, 1, 8, 4, 2]
    np.testing.assert_array_equal(view.map_vectors, ts.map_vectors)
    # the added boxes are encoded like the tokens': car 8 60 m ahead, 3.7 m to the right
    box = view.agent_vectors[0, ts.agent_mask.shape[1]]
    np.testing.assert_allclose(box[..., [0, 2]].mean(), 60.0, atol=1e-4)
    np.testing.assert_allclose(box[..., [1, 3]].mean(), -LANE_WIDTH, atol=1e-4)


def test_a_lane_change_behind_a_much_slower_car_beyond_the_tokens_is_masked():
    cars = [(200.0, 0.0, 0.0, 31.0), (275.0, LANE_WIDTH, 0.0, 11.0)]  # 75 m ahead, left
    world, ts = _scene(cars)
    alone = steering_conflicts(ts, W, MARGIN)[0].numpy()
    seen = steering_conflicts(with_far(ts, world, np.array([0])), W, MARGIN)[0].numpy()
    assert not alone.any()  # outside the tokens: every lane change open
    assert not seen[STRAIGHT] and not seen[W < 0].any()  # straight on and right stay open
    assert seen[(W > 0.04) & (W < 0.4)].all()  # into its lane within 2 s: masked


def test_a_fast_car_coming_from_behind_beyond_the_tokens_keeps_a_slow_car_in_its_lane():
    cars = [(200.0, 0.0, 0.0, 12.0), (140.0, LANE_WIDTH, 0.0, 33.0)]  # 60 m behind, left
    world, ts = _scene(cars)
    alone = steering_conflicts(ts, W, MARGIN)[0].numpy()
    seen = steering_conflicts(with_far(ts, world, np.array([0])), W, MARGIN)[0].numpy()
    assert not alone.any()
    assert not seen[STRAIGHT] and seen[(W > 0.2) & (W < 0.6)].all()
