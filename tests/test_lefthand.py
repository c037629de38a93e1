"""Networks where traffic keeps left (``netconvert --lefthand``): lane 0 is an edge's leftmost
lane and SUMO's "left" neighbours are on the geometric right, while lateral places and
blinkers stay geometric — the fence and the shadow must read the sides as they are."""

import libsumo
import pytest
from sumo_helpers import netconvert

from kigras_sumo.data.sumo_network import read_network
from kigras_sumo.sumo.run import COLLISIONS
from kigras_sumo.sumo.shadow import follow_caps
from kigras_sumo.sumo.world import lateral_room

NODES = '<node id="A" x="0" y="0"/><node id="B" x="600" y="0"/><node id="C" x="900" y="0"/>'
EDGES = ('<edge id="AB" from="A" to="B" numLanes="3" speed="25"/>'
         '<edge id="BC" from="B" to="C" numLanes="3" speed="25"/>')


@pytest.fixture(params=[False, True], ids=["righthand", "lefthand"])
def road(request, tmp_path):
    """libsumo on a straight 3-lane road, eastbound, keeping right or left."""
    net = netconvert(tmp_path, NODES, EDGES, *(["--lefthand"] if request.param else []))
    libsumo.start(["sumo", "-n", str(net), "--step-length", "0.1", "--no-step-log", "true",
                   "--no-warnings", "true", "--lateral-resolution", "0.8", *COLLISIONS])
    libsumo.route.add("r", ["AB", "BC"])
    yield libsumo, read_network(net), request.param
    libsumo.close()


def _add(sim, vid: str, lane: int, pos: float) -> None:
    sim.vehicle.add(vid, "r", departLane=str(lane), departPos=str(pos), departSpeed="10")


def test_sumos_sides_in_a_lefthand_network(road):
    """The facts the fixes rest on: lane 0 on the outside, lateral places geometric (+ to
    the left), SUMO's "left" followers those of the higher-index lane."""
    sim, net, lefthand = road
    assert net.lefthand == lefthand
    for vid, lane in (("c", 1), ("low", 0), ("high", 2)):
        _add(sim, vid, lane, 100.0 if vid == "c" else 60.0)
    sim.simulationStep()
    y = {v: sim.vehicle.getPosition(v)[1] for v in ("c", "low", "high")}
    assert (y["low"] > y["c"]) == lefthand  # heading east, +y is the left
    x, yc = sim.vehicle.getPosition("c")
    sim.vehicle.moveToXY("c", "", -1, x + 1.0, yc + 0.6, 90.0, keepRoute=2)  # 0.6 m left
    sim.simulationStep()
    assert sim.vehicle.getLateralLanePosition("c") == pytest.approx(0.6, abs=0.05)
    assert [f for f, _ in sim.vehicle.getLeftFollowers("c")] == ["high"]


def test_the_fence_has_its_room_on_the_sides_where_it_is(road):
    """A car in lane 0 has half a lane to the carriageway's edge on one side, two and a
    half on the other: the outside is the right where traffic keeps right, else the left."""
    sim, net, lefthand = road
    _add(sim, "c", 0, 100.0)
    sim.simulationStep()
    left, right, _, _ = lateral_room(sim, "c", 1.8, {}, net.lefthand)
    narrow, wide = 1.6 - 0.9, 3 * 3.2 - 1.6 - 0.9
    assert (left, right) == (pytest.approx(wide if not lefthand else narrow, abs=0.05),
                             pytest.approx(narrow if not lefthand else wide, abs=0.05))


def test_the_shadow_holds_the_follower_in_the_lane_reached_into(road):
    """A learned car in lane 1 reaching over its line towards lane 0: the SUMO car behind
    in lane 0 is the one held (4 m behind it at 10 m/s, it standing), not the one in lane 2."""
    sim, net, lefthand = road
    for vid, lane, pos in (("c", 1, 100.0), ("low", 0, 91.0), ("high", 2, 91.0)):
        _add(sim, vid, lane, pos)
    sim.simulationStep()
    toward_low = 1 if (sim.vehicle.getPosition("low")[1] > sim.vehicle.getPosition("c")[1]) \
        else -1  # +1: lane 0 lies to the left
    caps = follow_caps(sim, [("c", toward_low)], lambda v: 0.0, {"c"}, net.lefthand)
    assert set(caps) == {"low"}


def test_a_car_blinking_into_the_lane_is_a_merging_leader_on_either_side(road):
    """SUMO's neighbour queries are by lane index, its blinkers geometric: the car ahead in
    the next lane that blinks towards the learned car's lane is its merging leader."""
    from kigras_sumo.sumo.world import merging_leader

    sim, net, lefthand = road
    for vid, lane, pos in (("c", 1, 100.0), ("low", 0, 110.0), ("high", 2, 112.0)):
        _add(sim, vid, lane, pos)
    sim.simulationStep()
    low_left = sim.vehicle.getPosition("low")[1] > sim.vehicle.getPosition("c")[1]
    for into in ("low", "high"):  # blinker bits: 1 right, 2 left
        other = "high" if into == "low" else "low"
        on_left = low_left == (into == "low")
        sim.vehicle.setSignals(into, 1 if on_left else 2)  # towards c's lane
        sim.vehicle.setSignals(other, 1 if on_left else 2)  # the other side: away from it
        gap, _ = merging_leader(sim, "c", {"c"}, lambda v: 10.0, 10.0, net.lefthand)
        expected = sim.vehicle.getLanePosition(into) - 100.0 - 5.0  # less its length
        assert gap == pytest.approx(expected, abs=0.1)
