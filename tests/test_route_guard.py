"""The guard beyond safe speed: route keeping, bends, steering clear, restart, give-way, stuck."""

from dataclasses import replace
from pathlib import Path

import numpy as np
import torch
from sumo_helpers import fixed_policy, sumo_on

from kigras_sumo.actions import ActionVocab
from kigras_sumo.data.carfollowing import LANE_WIDTH, FollowingPair, pair_scene
from kigras_sumo.guard import GuardConfig, guard_logits
from kigras_sumo.rollout import RolloutConfig, rollout
from kigras_sumo.route_guard import off_route
from kigras_sumo.sampling import SamplingConfig
from kigras_sumo.tokens import StaticMap, WorldState, build_tokens
from kigras_sumo.types import AgentType

VOCAB = ActionVocab()
W = VOCAB.yaw_rate_values
CFG = GuardConfig()
GREEDY = SamplingConfig(mode="greedy")


def _scene():
    return pair_scene(FollowingPair("p", np.zeros(3), np.zeros(3), np.full(3, 500.0),
                                    np.zeros(3), 4.5, 1.8, 4.5, 1.8))


def _tokens(y: float, speed: float, route=(False, True, False)):
    """Ego on the straight three-lane road (centres y = −3.7, 0, 3.7) at lateral y, heading
    +x; its route: the lanes flagged in ``route`` (default the middle one)."""
    scene = _scene()
    world = WorldState(xy=np.array([[0.0, y]]), yaw=np.zeros(1), speed=np.array([speed]),
                       length=np.array([4.5]), width=np.array([1.8]),
                       agent_type=np.array([AgentType.VEHICLE], np.int8), valid=np.ones(1, bool))
    return build_tokens(world, np.array([0]), StaticMap.build(scene.roadmap),
                        scene.signals[:, 0], np.array([route]))


def _mask(ts):
    return off_route(ts, W, CFG.route_margin_m, CFG.route_heading_deg, CFG.route_horizon_s,
                     CFG.route_tolerance_m)[0].numpy()


def test_yaw_rates_whose_arc_leaves_the_route_lane_are_removed():
    v, h = 15.0, 2.25
    t = np.array([0.5, 1.0, 1.5])[None]
    w = np.where(np.abs(W) < 1e-6, 1e-9, W)[:, None]
    y = v * (1 - np.cos(w * t)) / w + h * np.sin(w * t)  # front bumper's lateral offset
    turned = np.abs(w * t).max(1) > np.radians(CFG.route_heading_deg)
    expected = (np.abs(y).max(1) > CFG.route_margin_m) | turned
    np.testing.assert_array_equal(_mask(_tokens(0.0, v)), expected)
    assert not expected[len(W) // 2] and expected.sum() > len(W) // 2  # a band around 0


def test_off_the_route_already_it_steers_back_and_never_loses_every_choice():
    removed = _mask(_tokens(LANE_WIDTH, 10.0))  # in the left lane; the route is the middle
    assert 0 < removed.sum() < len(W)
    assert (W[~removed] < 0).all()  # only rightward yaw rates remain: back to the route
    on_route_too = _mask(_tokens(LANE_WIDTH, 10.0, route=(False, True, True)))
    assert not on_route_too[len(W) // 2]  # both lanes on the route: going straight is fine


def test_without_route_pieces_nothing_is_removed():
    assert not _mask(_tokens(0.0, 15.0, route=(False, False, False))).any()


def test_the_guard_masks_every_acceleration_of_a_removed_yaw_rate():
    ts = _tokens(0.0, 15.0)
    guarded, removed = guard_logits(torch.zeros(1, len(VOCAB)), ts, CFG)
    grid = torch.isfinite(guarded[0]).reshape(VOCAB.num_accel, VOCAB.num_yaw_rate).numpy()
    np.testing.assert_array_equal(grid, np.broadcast_to(~_mask(ts), grid.shape))
    assert 0 < removed[0] < 1


def _steering_model(yaw_rate: float, accel: float = 0.0):
    """A tiny model whose greedy action is (accel, yaw_rate) and which prefers yaw rates
    near it (its logits fall with the distance to both)."""
    return fixed_policy(lambda u: -20.0 * np.abs(u[:, 0] - accel)
                        - 50.0 * np.abs(u[:, 1] - yaw_rate))


def test_a_guarded_rollout_keeps_a_drifting_model_on_its_road():
    t = 120
    pair = FollowingPair("drift", np.arange(t) * 0.1, np.full(t, 12.0), np.full(t, 900.0),
                         np.zeros(t), 4.5, 1.8, 4.5, 1.8)
    pair.follower_pos[:] = 12.0 * np.arange(t) * 0.1
    scene = pair_scene(pair)
    static = StaticMap.build(scene.roadmap)
    cfg = RolloutConfig(num_rollouts=1, current=10, history_smoothing_s=0.0, sampling=GREEDY)
    model = _steering_model(0.15)  # a steady left drift
    free = rollout(model, scene, static, cfg, np.array([0]))
    kept = rollout(model, scene, static, replace(cfg, guard=CFG), np.array([0]))
    edge = 1.5 * LANE_WIDTH  # the road's left edge (all three lanes are its route)
    assert free.states[:, 0, :, 1].max() > edge + 5.0
    assert np.abs(kept.states[:, 0, :, 1]).max() < edge


def _turn(guard):
    """Drive one vehicle straight-minded into a left turn (E→C→S) at the signalised
    intersection; returns the controller's release counts."""
    from kigras_sumo.sumo.controller import attach

    with sumo_on("intersection") as (sim, controllers):
        sim.trafficlight.setProgram("C", "off")  # no red light to wait at
        sim.route.add("r", ["EC", "CS"])
        sim.vehicle.add("car", "r", departPos="120", departSpeed="8", departLane="1")
        ctl = attach(sim, _steering_model(0.0), ids="car", guard=guard, sampling=GREEDY,
                     junctions="kigras")
        controllers.append(ctl)
        for _ in range(300):
            sim.simulationStep()
            if "car" not in ctl.driven and ctl.counters.driven:
                break
        return dict(ctl.counters.releases)


def test_in_sumo_route_keeping_takes_a_straight_minded_car_round_its_turn():
    assert _turn(replace(CFG, keep_route=False)).get("lost_lane", 0) == 1  # goes straight
    assert _turn(CFG) == {"route_end": 1}


def _bend_tokens(speed: float, radius: float | None):
    """Ego at the origin heading +x on a one-lane route: 30 m straight, then (radius
    given) a quarter circle to the right."""
    from kigras_sumo.types import MapType, RoadMap

    line = [np.array([[-20.0, 0.0], [30.0, 0.0]])]
    if radius is not None:
        phi = np.linspace(0.0, np.pi / 2, 40)
        line.append(np.stack([30.0 + radius * np.sin(phi), -radius * (1 - np.cos(phi))], -1))
    roadmap = RoadMap.from_polylines([np.concatenate(line)], [int(MapType.LANE_CENTRE)], [0],
                                     ["bend"])
    world = WorldState(xy=np.zeros((1, 2)), yaw=np.zeros(1), speed=np.array([speed]),
                       length=np.array([4.5]), width=np.array([1.8]),
                       agent_type=np.array([AgentType.VEHICLE], np.int8), valid=np.ones(1, bool))
    return build_tokens(world, np.array([0]), StaticMap.build(roadmap), np.zeros(1, np.int8),
                        np.ones((1, 1), bool))


def test_bends_ahead_cap_the_speed_so_that_the_car_can_take_them():
    from kigras_sumo.route_guard import curve_speed

    cap = curve_speed(_bend_tokens(12.0, 6.0), CFG.curve_lateral_accel, CFG.curve_decel)[0]
    # 3 m/s² in a 6 m bend (4.2 m/s), carried back over the ≈ 27.75 m to it at 2 m/s²
    assert abs(cap - np.sqrt(3.0 * 6.0 + 2 * 2.0 * 27.75)) < 0.6
    assert np.isinf(curve_speed(_bend_tokens(12.0, None), 3.0, 2.0)[0])
    guarded, _ = guard_logits(torch.zeros(1, len(VOCAB)), _bend_tokens(14.0, 6.0), CFG)
    allowed = torch.isfinite(guarded[0]).reshape(VOCAB.num_accel, -1).any(1).numpy()
    assert VOCAB.accel_values[allowed].max() < 0  # 14 m/s: slow down now


def test_a_driven_car_that_stands_for_stuck_s_goes_back_to_sumo():
    from kigras_sumo.sumo.controller import attach

    with sumo_on("freeway") as (sim, controllers):
        sim.route.add("r", ["AB", "BC", "CD"])
        sim.vehicle.add("car", "r", departPos="100", departSpeed="3", departLane="1")
        ctl = attach(sim, _steering_model(0.0, accel=-5.0), ids="car", sampling=GREEDY,
                     stuck_s=5.0)  # a model that brakes and stands, no guard to restart it
        controllers.append(ctl)
        for _ in range(150):
            sim.simulationStep()
        assert ctl.counters.releases == {"stuck": 1} and "car" in sim.vehicle.getIDList()


def test_a_vehicle_sumo_maps_to_no_lane_where_a_lane_meets_a_junction_is_still_on_the_road():
    from kigras_sumo.sumo.world import off_network

    with sumo_on("roundabout") as (sim, _):
        sim.route.add("r", ["A3R3", "R3R0", "R0A0"])
        sim.vehicle.add("v", "r", departPos="100", departSpeed="0")
        sim.simulationStep()
        sim.vehicle.moveToXY("v", "", -1, 1.08, -31.5, 0.0, keepRoute=2)  # A3R3 ends at y −31.53
        sim.simulationStep()
        assert sim.vehicle.getLaneID("v") == "" and not off_network(sim, "v", 2.0)
        sim.vehicle.moveToXY("v", "", -1, 12.0, -60.0, 0.0, keepRoute=2)  # in the field
        sim.simulationStep()
        assert sim.vehicle.getLaneID("v") == "" and off_network(sim, "v", 2.0)


def test_a_learned_left_turner_gives_way_to_an_oncoming_learned_car():
    from kigras_sumo.sumo.controller import attach

    with sumo_on("intersection") as (sim, controllers):
        sim.trafficlight.setPhase("C", 2)  # east-west green: straight 'G', left turns 'g'
        sim.trafficlight.setPhaseDuration("C", 1000.0)
        sim.route.add("left", ["EC", "CS"])
        sim.route.add("straight", ["WC", "CE"])
        # taken over 23 m before the line at 12.6 m/s: it can stop for S (from 160 m it was
        # 14 m, short of the 16 m it needs at 5 m/s², and the test passed or failed with
        # whatever it did inside the junction, where no give-way line holds it)
        sim.vehicle.add("L", "left", departPos="150", departSpeed="10", departLane="1")
        sim.vehicle.add("S", "straight", departPos="140", departSpeed="10", departLane="1")
        ctl = attach(sim, _steering_model(0.0), ids="L|S", guard=CFG, sampling=GREEDY,
                     junctions="kigras")
        controllers.append(ctl)
        collisions = 0  # without the learned give-way line: 347 collision reports, both stuck
        for _ in range(400):
            sim.simulationStep()
            collisions += len(sim.simulation.getCollisions())
        assert collisions == 0 and ctl.counters.releases == {"route_end": 2}


def test_a_standing_car_is_made_to_go_unless_its_light_says_stop():
    from kigras_sumo.types import SignalState

    scene = _scene()
    world = WorldState(xy=np.zeros((1, 2)), yaw=np.zeros(1), speed=np.zeros(1),
                       length=np.array([4.5]), width=np.array([1.8]),
                       agent_type=np.array([AgentType.VEHICLE], np.int8), valid=np.ones(1, bool))
    accel = np.repeat(VOCAB.accel_values, VOCAB.num_yaw_rate)
    for state, goes in ((SignalState.GREEN, True), (SignalState.RED, False)):
        ts = build_tokens(world, np.array([0]), StaticMap.build(scene.roadmap),
                          np.full(3, state, np.int8), np.ones((1, 3), bool))
        guarded, _ = guard_logits(torch.zeros(1, len(VOCAB)), ts, CFG)
        allowed = accel[torch.isfinite(guarded[0]).numpy()]
        assert (allowed.min() > 0) == goes  # free road: only accelerations remain
        # in SUMO the stop lines come as leaders: the tokens' red no longer holds a car
        # (inside a junction its own lane shows red)
        sumo, _ = guard_logits(torch.zeros(1, len(VOCAB)), ts, CFG,
                               leaders=(np.array([np.inf]), np.zeros(1)))
        assert accel[torch.isfinite(sumo[0]).numpy()].min() > 0


def test_a_slow_car_with_the_way_clear_pulls_away_and_one_close_behind_its_leader_may_brake():
    accel = np.repeat(VOCAB.accel_values, VOCAB.num_yaw_rate)

    def slowest(speed: float, gap: float, v_lead: float) -> float:
        ts = _tokens(0.0, speed)
        guarded, _ = guard_logits(torch.zeros(1, len(VOCAB)), ts, CFG,
                                  leaders=(np.array([gap]), np.array([v_lead])))
        return float(accel[torch.isfinite(guarded[0]).numpy()].min())

    assert slowest(4.0, np.inf, 0.0) >= CFG.keep_up_accel - 1e-9  # free road: pull away
    assert slowest(4.0, 30.0, 8.0) >= CFG.keep_up_accel - 1e-9  # its leader drives off
    assert slowest(4.0, 4.0, 4.0) == VOCAB.accel_values.min()  # close behind: its choice
    assert slowest(12.0, np.inf, 0.0) == VOCAB.accel_values.min()  # fast already
    tokens_only, _ = guard_logits(torch.zeros(1, len(VOCAB)), _tokens(0.0, 4.0), CFG)
    assert accel[torch.isfinite(tokens_only[0]).numpy()].min() < 0.0  # SUMO only
    off = replace(CFG, keep_up_below=0.0)
    ts = _tokens(0.0, 4.0)
    guarded, _ = guard_logits(torch.zeros(1, len(VOCAB)), ts, off,
                              leaders=(np.array([np.inf]), np.zeros(1)))
    assert accel[torch.isfinite(guarded[0]).numpy()].min() == VOCAB.accel_values.min()


def test_no_pulling_away_while_a_car_beside_closes_in_or_one_crosses_ahead():
    accel = np.repeat(VOCAB.accel_values, VOCAB.num_yaw_rate)

    def slowest(xy, heading_deg: float) -> float:
        """Ego at 4 m/s in the middle lane; another car at ``xy`` (m) doing 8 m/s."""
        world = WorldState(xy=np.array([[0.0, 0.0], xy]), yaw=np.radians([0.0, heading_deg]),
                           speed=np.array([4.0, 8.0]), length=np.full(2, 4.5),
                           width=np.full(2, 1.8),
                           agent_type=np.full(2, AgentType.VEHICLE, np.int8),
                           valid=np.ones(2, bool))
        ts = build_tokens(world, np.array([0]), StaticMap.build(_scene().roadmap),
                          _scene().signals[:, 0], np.array([(False, True, False)]))
        guarded, _ = guard_logits(torch.zeros(1, len(VOCAB)), ts, CFG,
                                  leaders=(np.array([np.inf]), np.zeros(1)))
        return float(accel[torch.isfinite(guarded[0]).numpy()].min())

    assert slowest((5.0, 3.7), 0.0) >= CFG.keep_up_accel - 1e-9  # beside, keeping its lane
    assert slowest((5.0, 3.7), -10.0) < 0.0  # beside, changing into ours: the model's call
    assert slowest((20.0, 8.0), -90.0) < 0.0  # crossing ahead


def test_a_lane_that_leaves_the_route_ends_in_a_stop_and_the_car_goes_back_to_sumo():
    from kigras_sumo.sumo.controller import attach
    from kigras_sumo.sumo.world import lane_end

    with sumo_on("freeway") as (sim, controllers):
        sim.route.add("r", ["BC", "CD"])  # BC_0 leads only to the off-ramp CR2
        sim.vehicle.add("car", "r", departPos="600", departSpeed="12", departLane="0")
        sim.vehicle.add("next", "r", departPos="600", departSpeed="12", departLane="1")
        sim.simulationStep()
        cache: dict = {}
        length = sim.lane.getLength("BC_0")
        left = length - sim.vehicle.getLanePosition("car")
        assert abs(lane_end(sim, "car", ("BC", "CD"), cache) - left) < 1e-6
        assert lane_end(sim, "next", ("BC", "CD"), cache) == np.inf  # BC_1 leads on to CD
        assert lane_end(sim, "car", ("AB", "BC"), cache) == np.inf  # not its route's edge
        assert lane_end(sim, "car", None, cache) == np.inf  # the route's last edge
        sim.vehicle.remove("next")
        sim.vehicle.setLaneChangeMode("car", 0)  # SUMO would leave BC_0 before the takeover
        speed_only = replace(CFG, keep_route=False, steer_clear=False)
        ctl = attach(sim, _steering_model(0.0, accel=1.0), ids="car", guard=speed_only,
                     sampling=GREEDY, lane_end_s=3.0, junctions="kigras")
        controllers.append(ctl)
        ends = []
        for _ in range(400):
            sim.simulationStep()
            if "car" in ctl.driven:
                ends.append(length - sim.vehicle.getLanePosition("car"))
        assert ctl.counters.releases == {"lane_end": 1}
        assert 0.0 <= min(ends) < 5.0  # it stopped at the end of BC_0, not on the ramp
        assert "car" in sim.vehicle.getIDList() and sim.vehicle.getRoadID("car") == "BC"


def test_a_learned_car_lets_in_a_sumo_car_that_must_change_into_its_lane():
    """A SUMO car in BC_1 bound for the exit (BC_0 → CR2) beside a platoon of learned cars
    in BC_0 that hold their speed: the one behind it follows the blinking car as a leader
    and opens the gap (without: it stood at the end of BC_1 — the freeway's weave)."""
    from kigras_sumo.sumo.controller import attach

    def run(guard):
        with sumo_on("freeway") as (sim, controllers):
            sim.route.add("exit", ["BC", "CR2"])
            sim.vehicle.add("m", "exit", departPos="640", departSpeed="8", departLane="1")
            for k in reversed(range(6)):  # a platoon 10 m front to front, no gap for m
                sim.vehicle.add(f"c{k}", "exit", departPos=str(600 + 10 * k), departSpeed="8",
                                departLane="0")
            ctl = attach(sim, _steering_model(0.0), ids="^c", guard=guard, sampling=GREEDY)
            controllers.append(ctl)
            lanes = []
            for _ in range(200):
                sim.simulationStep()
                if "m" in sim.vehicle.getIDList():
                    lanes.append(sim.vehicle.getLaneID("m"))
            return lanes

    assert "BC_0" in run(CFG) and "CR2_0" in run(CFG)


def test_a_car_released_on_an_internal_lane_that_leads_elsewhere_gets_its_route_back():
    """At the freeway's diverge SUMO mapped an off-ramp truck onto the junction lane to
    the main road (its route became SUMO's, BC → CD) and SUMO refuses the demand's route
    there; put back at the end of the ramp's lane BC_0 with that route it stood for the
    rest of the hour. The route is restored once SUMO has moved it back onto BC."""
    from kigras_sumo.sumo.handback import ROUTE_RETRIES, put_back, retry_routes

    with sumo_on("freeway") as (sim, _):
        sim.route.add("exit", ["BC", "CR2"])
        sim.vehicle.add("v", "exit", departLane="0", departPos="700", departSpeed="7")
        sim.simulationStep()
        sim.vehicle.setSpeedMode("v", 0)
        sim.vehicle.setLaneChangeMode("v", 0)
        for x in (1476.0, 1478.5, 1479.5):  # along BC_1's line into the junction
            sim.vehicle.moveToXY("v", "", -1, x, -14.4, 90.0, keepRoute=2)
            sim.simulationStep()
        assert sim.vehicle.getLaneID("v") == ":C_1_0"
        assert sim.vehicle.getRoute("v") == ("BC", "CD")  # SUMO's, not the demand's
        state = np.array([1478.19 - 2.5, -16.84, np.radians(-2.6), 7.0])  # BC_0's end
        assert not put_back(sim, "v", state, ("BC", "CR2"))  # refused on :C_1_0
        pending = {"v": [("BC", "CR2"), ROUTE_RETRIES]}
        sim.vehicle.setSpeedMode("v", 31)
        sim.vehicle.setLaneChangeMode("v", 1621)
        roads = []
        for _ in range(300):
            sim.simulationStep()
            present = set(sim.vehicle.getIDList())
            retry_routes(sim, pending, present)
            if "v" not in present:
                break  # arrived at the end of its route
            roads.append(sim.vehicle.getRoadID("v"))
        assert not pending  # restored (BC_0's end, then the ramp)
        assert "CR2" in roads  # without the retry: BC → CD at the end of BC_0, standing


def test_straight_on_stays_open_where_the_tokens_pieces_stop_ahead_in_every_lane():
    # the freeway's six-lane weave, the leftmost lane at 27.7 m/s: the tokens' 64 pieces
    # stop ~42 m ahead in every lane; the checkpoint straight on at 1.5 s lies past its
    # lane's last piece but within the reach of a lane 16 m aside (seed 24, 290.5 s)
    import sumolib

    from kigras_sumo.data.sumo_network import read_network
    from kigras_sumo.geometry import front_to_centre

    path = Path(__file__).resolve().parents[1] / "networks" / "freeway" / "freeway.net.xml"
    net, shapes = read_network(path), sumolib.net.readNet(str(path))
    lane = shapes.getLane("BC_5")
    x, y = sumolib.geomhelper.positionAtShapeOffset(lane.getShape(), 300.0)
    (x0, y0), (x1, y1) = lane.getShape()[:2]  # a straight lane
    yaw = np.arctan2(y1 - y0, x1 - x0)
    centre = front_to_centre(np.array([[x, y]]), np.array([yaw]), np.array([4.5]))[0]
    world = WorldState(xy=centre[None], yaw=np.array([yaw]), speed=np.array([27.7]),
                       length=np.array([4.5]), width=np.array([1.8]),
                       agent_type=np.array([AgentType.VEHICLE], np.int8), valid=np.ones(1, bool))
    route = np.array([[lid.split("_")[0] in ("AB", "BC", "CD", ":B", ":C")
                       for lid in net.roadmap.lane_ids]])
    ts = build_tokens(world, np.array([0]), StaticMap.build(net.roadmap),
                      np.zeros(len(net.roadmap.lane_ids), np.int8), route)
    w = VOCAB.yaw_rate_values
    removed = off_route(ts, w, CFG.route_margin_m, CFG.route_heading_deg, CFG.route_horizon_s,
                        CFG.route_tolerance_m)[0].numpy()
    assert not removed[(w > -0.06) & (w < 0.01)].any()  # straight on, a nudge right
    assert removed[w > 0.04].all()  # left of the leftmost lane: off the road
