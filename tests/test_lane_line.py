"""The lane line in slow traffic (kigras_sumo.lane_line): no creeping over it into an
occupied next lane — the queue contacts of SUMO's tools/game/ramp."""

import numpy as np
import pytest
from synthetic import three_lane_scene

from kigras_sumo.actions import ActionVocab
from kigras_sumo.data.carfollowing import LANE_WIDTH
from kigras_sumo.guard import GuardConfig, hard_lateral
from kigras_sumo.lane_line import LINE_ALLOWANCE_M, SETTLE_SPEED, line_mask, occupied_sides

VOCAB = ActionVocab()
W = VOCAB.yaw_rate_values
STRAIGHT = int(np.abs(W).argmin())
HALF_CAR = 0.9  # the scene's boxes are 1.8 m wide


def _line_rooms(y: float) -> tuple[np.ndarray, np.ndarray]:
    """Room (m) between car 0's sides and its lane's lines, its centre ``y`` m left of the
    lane's centre (the scene's lanes LANE_WIDTH wide)."""
    half = 0.5 * LANE_WIDTH
    return np.array([half - y - HALF_CAR]), np.array([half + y - HALF_CAR])


def _mask(y: float, heading: float, speed: float, others: list) -> np.ndarray:
    ts = three_lane_scene([(0.0, y, heading, speed), *others])[1]
    left, right = _line_rooms(y)
    return line_mask(ts, left, right, np.array([heading]), np.array([speed]), W)[0].numpy()


BESIDE = (2.0, LANE_WIDTH, 0.0, 0.0)  # a car standing in the next lane, 2 m ahead


def test_a_slow_car_creeping_over_its_line_beside_a_car_there_turns_back_or_straightens():
    """The ramp's queue: creeping left at 3 m/s and 4°, its side 0.2 m over the line."""
    y, heading, speed = 0.5 * LANE_WIDTH - HALF_CAR + 0.2, np.radians(4.0), 3.0
    hit = _mask(y, heading, speed, [BESIDE])
    assert hit[STRAIGHT]  # yaw rate 0 carries the side farther over
    assert hit[W > 0].all()
    straightens = W <= -heading / 0.5  # the heading back to the lane's within a decision
    assert not hit[straightens].all() and not hit.all()


def test_nothing_beside_faster_traffic_or_a_car_far_ahead_leaves_the_line_open():
    y = 0.5 * LANE_WIDTH - HALF_CAR + 0.2
    heading = np.radians(4.0)
    assert not _mask(y, heading, 3.0, []).any()
    assert not _mask(y, heading, SETTLE_SPEED + 1.0, [BESIDE]).any()
    assert not _mask(y, heading, 3.0, [(25.0, LANE_WIDTH, 0.0, 0.0)]).any()
    assert not _mask(y, heading, 3.0, [(2.0, -LANE_WIDTH, 0.0, 0.0)]).any()  # the other side


def test_inside_the_allowance_the_car_may_reach_over_the_line_but_not_beyond():
    """Centred, heading 4° left at 3 m/s: its side reaches the line within the horizon
    but not LINE_ALLOWANCE_M beyond it — open; 0.25 m over already, it would be."""
    assert not _mask(0.0, np.radians(4.0), 3.0, [BESIDE])[STRAIGHT]
    near = 0.5 * LANE_WIDTH - HALF_CAR + LINE_ALLOWANCE_M - 0.05
    assert _mask(near, np.radians(4.0), 3.0, [BESIDE])[STRAIGHT]


def test_the_next_lane_is_occupied_by_a_box_reaching_into_it_not_by_one_in_our_lane():
    ts = three_lane_scene([(0.0, 0.0, 0.0, 3.0), (6.0, 0.0, 0.0, 3.0),
                           (-3.0, -LANE_WIDTH + 1.0, 0.0, 0.0)])[1]
    left, right = _line_rooms(0.0)
    occ_l, occ_r = occupied_sides(ts, left, right)
    assert not occ_l[0] and occ_r[0]
    occ_l, occ_r = occupied_sides(ts, np.array([np.inf]), np.array([np.inf]))
    assert not occ_l[0] and not occ_r[0]  # no line known: no rule


def test_the_guard_applies_it_with_the_fences_line_columns_only():
    y = 0.5 * LANE_WIDTH - HALF_CAR + 0.2
    heading = np.radians(4.0)
    ts = three_lane_scene([(0.0, y, heading, 3.0), BESIDE])[1]
    left, right = _line_rooms(y)
    far = np.array([10.0])
    fence4 = (far, far, np.array([heading]), np.zeros(1))
    fence6 = (*fence4, left, right)
    assert hard_lateral(ts, GuardConfig(keep_route=False), VOCAB, fence6)[0, STRAIGHT]
    assert not hard_lateral(ts, GuardConfig(keep_route=False), VOCAB, fence4)[0, STRAIGHT]
    off = GuardConfig(keep_route=False, lane_line=False)
    assert not hard_lateral(ts, off, VOCAB, fence6)[0, STRAIGHT]


@pytest.mark.parametrize("lefthand", [False, True])
def test_the_line_rooms_from_sumo_and_none_where_the_lane_must_be_left(tmp_path, lefthand):
    """libsumo: a car placed 1 m left of its lane's centre on a 3-lane road (3.2 m lanes)
    has 1.6 − 1 − 0.9 m to its left line and 1.6 + 1 − 0.9 to its right; on the lane that
    ends before the next edge of its route (netconvert drops the outermost), none."""
    import libsumo
    from sumo_helpers import netconvert

    from kigras_sumo.sumo.guard_inputs import carriageway_fence
    from kigras_sumo.sumo.run import COLLISIONS

    nodes = '<node id="A" x="0" y="0"/><node id="B" x="400" y="0"/><node id="C" x="700" y="0"/>'
    edges = ('<edge id="AB" from="A" to="B" numLanes="3" speed="20"/>'
             '<edge id="BC" from="B" to="C" numLanes="2" speed="20"/>')
    net = netconvert(tmp_path, nodes, edges, *(["--lefthand"] if lefthand else []))
    libsumo.start(["sumo", "-n", str(net), "--step-length", "0.1", "--no-step-log", "true",
                   "--no-warnings", "true", "--lateral-resolution", "0.8", *COLLISIONS])
    try:
        libsumo.route.add("r", ["AB", "BC"])
        ends = next(str(k) for k in range(3) if not libsumo.lane.getLinks(f"AB_{k}"))
        libsumo.vehicle.add("c", "r", departLane="1", departPos="100", departSpeed="5")
        libsumo.vehicle.add("e", "r", departLane=ends, departPos="100", departSpeed="5")
        libsumo.simulationStep()
        x, y = libsumo.vehicle.getPosition("c")
        libsumo.vehicle.moveToXY("c", "", -1, x + 0.5, y + 1.0, 90.0, keepRoute=2)
        libsumo.simulationStep()
        fence = carriageway_fence(libsumo, ["c", "e"], [1.8, 1.8], {}, lefthand,
                                  [("AB", "BC"), ("AB", "BC")], {})
        assert len(fence) == 6
        assert fence[4][0] == pytest.approx(1.6 - 1.0 - 0.9, abs=0.05)
        assert fence[5][0] == pytest.approx(1.6 + 1.0 - 0.9, abs=0.05)
        assert np.isinf(fence[4][1]) and np.isinf(fence[5][1])
    finally:
        libsumo.close()
