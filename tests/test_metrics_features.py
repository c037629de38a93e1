import math

import numpy as np
import pytest

from kigras_sumo.geometry import box_corners
from kigras_sumo.metrics.features import (
    angular_speed,
    box_distance,
    linear_acceleration,
    linear_speed,
    rounded_box_distance,
)


def test_kinematic_features_of_a_uniformly_accelerating_turning_car():
    dt, t = 0.1, np.arange(20) * 0.1
    xy = np.column_stack([3.0 * t + 0.5 * 2.0 * t**2, np.zeros_like(t)])
    valid = np.ones(20, bool)
    v = linear_speed(xy, valid, dt)
    assert not v.valid[0] and not v.valid[-1] and v.valid[1:-1].all()
    np.testing.assert_allclose(v.value[1:-1], 3.0 + 2.0 * t[1:-1], atol=1e-9)
    a = linear_acceleration(xy, valid, dt)
    np.testing.assert_allclose(a.value[2:-2], 2.0, atol=1e-9)
    yaw = np.angle(np.exp(1j * (3.0 + 0.4 * t)))  # crosses ±π
    np.testing.assert_allclose(angular_speed(yaw, valid, dt).value[1:-1], 0.4, atol=1e-9)


def test_gaps_invalidate_their_neighbours():
    valid = np.ones(10, bool)
    valid[5] = False
    v = linear_speed(np.zeros((10, 2)), valid, 0.1)
    assert v.valid.tolist() == [False, True, True, True, False, True, False, True, True, False]


def _box(x, y, yaw, length=4.0, width=2.0):
    return box_corners(np.array([x, y]), np.array(yaw), length, width)


def test_box_distance_apart_touching_overlapping_and_corner_to_corner():
    assert box_distance(_box(0, 0, 0), _box(7, 0, 0)) == pytest.approx(3.0)  # 7 − 2 − 2
    assert box_distance(_box(0, 0, 0), _box(4, 0, 0)) == pytest.approx(0.0, abs=1e-12)
    assert box_distance(_box(0, 0, 0), _box(3, 0, 0)) == pytest.approx(-1.0)
    # corner to corner: the gap is diagonal, longer than any axis separation
    assert box_distance(_box(0, 0, 0), _box(7, 5, 0)) == pytest.approx(math.hypot(3, 3))
    # rotated by 45°: its corner points at the first box's side
    d = box_distance(_box(0, 0, 0), _box(2 + 1 + math.sqrt(2), 0, math.pi / 4, 2, 2))
    assert d == pytest.approx(1.0)


def test_rounded_boxes_keep_side_distances_and_round_the_corners():
    one, two = (np.array([0.0, 0.0]), 0.0, 4.0, 2.0), (np.array([7.0, 0.0]), 0.0, 4.0, 2.0)
    assert rounded_box_distance(*one, *two) == pytest.approx(3.0)  # sides are unchanged
    diag = (np.array([7.0, 5.0]), 0.0, 4.0, 2.0)
    r = 0.35 * 2.0
    want = math.hypot(3 + 2 * r, 3 + 2 * r) - 2 * r  # core corners are moved in by r
    assert rounded_box_distance(*one, *diag) == pytest.approx(want)
    assert rounded_box_distance(*one, *diag) > box_distance(_box(0, 0, 0), _box(7, 5, 0))


def test_signed_road_edge_distance_on_a_real_lane_map():
    import shapely

    from kigras_sumo.metrics.map_features import (
        distance_to_road_edge,
        edge_segments,
        signed_edge_distance,
    )
    from kigras_sumo.roadmap import road_edges
    from kigras_sumo.types import RoadMap

    road = shapely.Polygon([(0, -4), (100, -4), (100, 4), (0, 4)])  # an 8 m wide road
    edges, _ = road_edges([road], caps=[np.array([[0, -4], [0, 4]]), np.array([[100, -4],
                                                                               [100, 4]])])
    rm = RoadMap.from_polylines(edges, [2] * len(edges), [-1] * len(edges), [])
    seg = edge_segments(rm)
    d = signed_edge_distance(np.array([[50.0, 0.0], [50.0, 3.0], [50.0, 6.0], [50.0, -5.0]]), seg)
    np.testing.assert_allclose(d, [-4.0, -1.0, 2.0, 1.0])
    # a car whose corner sticks 0.2 m over the upper edge
    box = distance_to_road_edge(np.array([[[50.0, 3.2]]]), np.zeros((1, 1)), np.array([4.0]),
                                np.array([2.0]), np.ones((1, 1), bool), seg)
    assert box.value[0, 0] == pytest.approx(0.2)


def test_time_to_collision_of_a_closing_pair():
    from kigras_sumo.metrics.features import time_to_collision

    # follower at 0 doing 20 m/s, leader 30 m ahead doing 10 m/s, a third car beside
    xy = np.array([[[0.0, 0.0]], [[30.0, 0.0]], [[10.0, 4.0]]])
    ttc = time_to_collision(xy, np.zeros((3, 1)), np.array([[20.0], [10.0], [20.0]]),
                            np.full(3, 4.0), np.full(3, 2.0), np.ones((3, 1), bool))
    assert ttc.value[0, 0] == pytest.approx((30 - 4) / 10)  # 2.6 s
    assert ttc.value[1, 0] == 5.0 and ttc.value[2, 0] == 5.0  # nothing ahead: the cap


def test_red_light_crossing():
    from kigras_sumo.metrics.map_features import red_light_violations
    from kigras_sumo.types import MapType, RoadMap, SignalState

    rm = RoadMap.from_polylines([np.array([[0.0, 0], [20, 0]]), np.array([[10.0, -2], [10, 2]])],
                                [MapType.LANE_CENTRE, MapType.STOP_LINE], [0, 0], ["lane"])
    xy = np.stack([np.column_stack([np.arange(5) * 3.0, np.zeros(5)]),  # crosses x = 10
                   np.column_stack([np.arange(5) * 1.0, np.zeros(5)])])  # stops short
    red = np.full((1, 5), SignalState.RED, np.int8)
    green = np.full((1, 5), SignalState.GREEN, np.int8)
    valid = np.ones((2, 5), bool)
    assert red_light_violations(xy, valid, rm, red).tolist() == [True, False]
    assert red_light_violations(xy, valid, rm, green).tolist() == [False, False]


def test_signed_edge_distance_equals_brute_force_near_and_far():
    from kigras_sumo.metrics.map_features import signed_edge_distance

    rng = np.random.default_rng(0)
    pts = np.cumsum(rng.normal(size=(300, 2)) * 5, 0)
    seg = np.stack([pts[:-1], pts[1:]], 1)
    near = pts[rng.integers(0, 300, 3000)] + rng.normal(size=(3000, 2)) * 3
    far = rng.uniform(pts.min(0) - 50, pts.max(0) + 50, size=(1000, 2))
    p = np.concatenate([near, far, [[np.nan, np.nan]]])
    d = signed_edge_distance(p, seg)
    a, ab = seg[:, 0], seg[:, 1] - seg[:, 0]
    q = p[:-1, None]
    t = np.clip(((q - a) * ab).sum(-1) / (ab * ab).sum(-1), 0, 1)
    ref = np.linalg.norm(a + t[..., None] * ab - q, axis=-1).min(1)
    np.testing.assert_allclose(np.abs(d[:-1]), ref, atol=1e-9)
    assert np.isinf(d[-1])


def test_closed_form_rectangle_distance_equals_the_corner_one():
    from kigras_sumo.geometry import box_corners
    from kigras_sumo.metrics.features import rect_distance

    rng = np.random.default_rng(0)
    n = 20000
    xy1, xy2 = rng.uniform(-5, 5, (2, n, 2))
    yaw1, yaw2 = rng.uniform(-4, 4, (2, n))
    l1, w1, l2, w2 = rng.uniform(0.5, 6, (4, n))
    got = rect_distance(xy1, yaw1, l1 / 2, w1 / 2, xy2, yaw2, l2 / 2, w2 / 2)
    ref = box_distance(box_corners(xy1, yaw1, l1, w1), box_corners(xy2, yaw2, l2, w2))
    np.testing.assert_allclose(got, ref, atol=1e-9)
    assert 0.1 < (got < 0).mean() < 0.9  # both overlapping and apart pairs were tried
