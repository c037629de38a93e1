from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import torch
from crowd import cars, crowd
from sumo_helpers import fixed_policy

from kigras_sumo.actions import ActionVocab
from kigras_sumo.data.carfollowing import FollowingPair, pair_scene
from kigras_sumo.guard import GuardConfig, guard_logits, leader_ahead, safe_speed
from kigras_sumo.rollout import RolloutConfig, rollout
from kigras_sumo.sampling import SamplingConfig
from kigras_sumo.tokens import StaticMap, WorldState, build_tokens
from kigras_sumo.types import AgentType

ROOT = Path(__file__).resolve().parents[1]
VOCAB = ActionVocab()


def _tokens(world):
    scene = pair_scene(FollowingPair("p", np.zeros(3), np.zeros(3), np.full(3, 50.0),
                                     np.zeros(3), 4.5, 1.8, 4.5, 1.8))
    return build_tokens(world, np.array([0]), StaticMap.build(scene.roadmap),
                        scene.signals[:, 0], scene.routes[[0]])


def test_the_leader_is_the_nearest_box_in_the_corridor_ahead():
    # ego at the origin at 15 m/s; ahead: a stopped car 24.5 m (gap 20 m) in its lane, a
    # nearer one in the next lane, one behind, and one crossing at 40 m
    world = cars([[0, 0], [24.5, 0.3], [10, 3.6], [-10, 0], [40, 0]],
                 [0, 0, 0, 0, np.pi / 2], [15, 0, 20, 15, 8])
    gap, v_lead = leader_ahead(_tokens(world), corridor_m=0.3)
    np.testing.assert_allclose(gap, [20.0], atol=1e-4)
    np.testing.assert_allclose(v_lead, [0.0], atol=1e-6)
    moving = cars([[0, 0], [30, 0]], [0, 0.2], [15, 10])
    gap, v_lead = leader_ahead(_tokens(moving), 0.3)
    # its rear corner at 27.62 m, 25.37 m from the front; as circles (rounded corners) 25.53
    assert 25.3 < gap[0] < 25.6 and v_lead[0] == pytest.approx(10 * np.cos(0.2), abs=1e-4)
    truck = WorldState(xy=np.array([[0.0, 0.0], [5.0, 3.2]]), yaw=np.array([0.0, 0.15]),
                       speed=np.array([0.0, 5.0]), length=np.array([4.5, 12.0]),
                       width=np.array([1.8, 2.5]), agent_type=np.full(2, AgentType.VEHICLE,
                                                                      np.int8),
                       valid=np.ones(2, bool))  # a truck in the next lane at 8.6°: its
    assert np.isinf(leader_ahead(_tokens(truck), 0.3)[0][0])  # extent (x, y) would be
    closer = replace(truck, xy=np.array([[0.0, 0.0], [5.0, 2.2]]))  # ahead; its box is not
    assert np.isfinite(leader_ahead(_tokens(closer), 0.3)[0][0])
    free = cars([[0, 0], [-30, 0]], [0, 0], [15, 15])
    gap, v_lead = leader_ahead(_tokens(free), 0.3)
    assert np.isinf(gap[0]) and v_lead[0] == 0.0


def test_a_nearer_faster_box_does_not_hide_a_standing_one_from_the_guard():
    """Traced (a random network): a car passing in the next lane reached into the standing
    ego's corridor 0 m ahead at 5.6 m/s; the standing car 1.3 m beyond it was hidden, the
    restart rule saw the way clear (safe speed 3.8 m/s) and made the ego go into it."""
    cfg = GuardConfig()
    world = cars([[0, 0], [2.2, -1.8], [5.9, 0.3]], [0, 0.07, 0], [0, 5.6, 0])
    gap, v_lead = leader_ahead(_tokens(world), cfg.corridor_m, cfg)
    assert 1.0 < gap[0] < 1.6 and v_lead[0] == 0.0  # the standing car, not the passing one
    nearest, _ = leader_ahead(_tokens(world), cfg.corridor_m)  # without cfg: the nearest
    assert nearest[0] == 0.0
    guarded, _ = guard_logits(torch.zeros(1, len(VOCAB)), _tokens(world), cfg)
    kept = torch.isfinite(guarded[0])
    accel = torch.as_tensor(VOCAB.decode(np.arange(len(VOCAB)))[:, 0])
    assert bool(kept[accel <= 0.0].any())  # standing still is allowed
    assert not bool(kept[accel > 2.0].any())  # going is not (safe speed 0.7 m/s)


def test_safe_speed_is_krauss_and_lets_a_stopped_follower_wait():
    cfg = GuardConfig()
    v = safe_speed(np.array([21.0, 1.0, np.inf]), np.array([0.0, 0.0, 5.0]), cfg)
    bt = 4.5 * 0.5
    assert v[0] == pytest.approx(-bt + np.sqrt(bt ** 2 + 2 * 4.5 * 20.0))
    assert v[1] == pytest.approx(0.0) and np.isinf(v[2])


SPEED_ONLY = GuardConfig(keep_route=False)  # the longitudinal half alone


def test_unsafe_accelerations_are_masked_and_the_strongest_braking_remains():
    world = cars([[0, 0], [24.5, 0]], [0, 0], [15, 0])  # needs hard braking
    ts = _tokens(world)
    logits = torch.zeros(1, len(VOCAB))
    guarded, removed = guard_logits(logits, ts, SPEED_ONLY)
    v_safe = safe_speed(np.array([20.0]), np.array([0.0]), GuardConfig())[0]
    a_max = (v_safe - 15.0) / 0.5
    accel = np.repeat(VOCAB.accel_values, VOCAB.num_yaw_rate)
    allowed = torch.isfinite(guarded[0]).numpy()
    np.testing.assert_array_equal(allowed, (accel <= a_max + 1e-5) | (accel == accel.min()))
    assert removed[0] == pytest.approx(1 - allowed.mean(), abs=1e-5)
    wall = cars([[0, 0], [5.0, 0]], [0, 0], [15, 0])  # too late to stop: brake fully
    guarded, _ = guard_logits(logits, _tokens(wall), SPEED_ONLY)
    assert set(accel[torch.isfinite(guarded[0]).numpy()]) == {accel.min()}
    free = cars([[0, 0]], [0], [15])
    guarded, removed = guard_logits(logits, _tokens(free), SPEED_ONLY)
    assert torch.isfinite(guarded).all() and removed[0] == 0


def _full_throttle_model():
    """A tiny model that wants as much acceleration as it can get, straight ahead: its
    logits grow with the acceleration and fall steeply with the yaw rate."""
    return fixed_policy(lambda u: 4.0 * u[:, 0] - 200.0 * np.abs(u[:, 1]))


GREEDY = SamplingConfig(mode="greedy")


def test_a_guarded_rollout_stops_behind_a_stopped_car():
    t = 120
    pair = FollowingPair("stop", np.arange(t) * 0.1, np.full(t, 15.0), np.full(t, 60.0),
                         np.zeros(t), 4.5, 1.8, 4.5, 1.8)
    pair.follower_pos[:] = 15.0 * np.arange(t) * 0.1  # the log: 15 m/s towards it
    scene = pair_scene(pair)
    static = StaticMap.build(scene.roadmap)
    cfg = RolloutConfig(num_rollouts=1, current=10, history_smoothing_s=0.0, sampling=GREEDY)
    driven = np.array([0])
    free = rollout(_full_throttle_model(), scene, static, cfg, driven)
    safe = rollout(_full_throttle_model(), scene, static, replace(cfg, guard=GuardConfig()),
                   driven)
    leader_rear = 60.0 - 4.5
    front = lambda r: r.states[:, 0, :, 0] + 2.25  # noqa: E731 - follower's front bumper
    assert front(free).max() > leader_rear  # unguarded: it drives into the car
    assert front(safe).max() < leader_rear and safe.states[:, 0, -1, 3].max() < 0.5


def test_the_guard_in_sumo_stops_a_driven_car_behind_a_stopped_one():
    import libsumo as sim

    from kigras_sumo.sumo.controller import attach
    from kigras_sumo.sumo.run import COLLISIONS

    sim.start(["sumo", "-n", str(ROOT / "networks/freeway/freeway.net.xml"), "--step-length",
               "0.1", "--no-step-log", "true", "--no-warnings", "true", *COLLISIONS])
    try:
        sim.route.add("r", ["AB", "BC", "CD"])  # (released on its last edge)
        sim.vehicle.add("leader", "r", departPos="300", departSpeed="0", departLane="2")
        # 150 m behind it: beyond the tokens' 50 m, the leader along its lane rules
        sim.vehicle.add("follower", "r", departPos="150", departSpeed="12", departLane="2")
        sim.simulationStep()
        sim.vehicle.setSpeedMode("leader", 0)
        for v in ("leader", "follower"):  # no overtaking: it must stop behind the leader
            sim.vehicle.setLaneChangeMode(v, 0)
        sim.vehicle.setSpeed("leader", 0.0)
        ctl = attach(sim, _full_throttle_model(), ids="follower", guard=GuardConfig(),
                     sampling=GREEDY)
        collisions = 0
        for _ in range(400):
            sim.simulationStep()
            collisions += len(sim.simulation.getCollisions())
        assert ctl.counters.driven == 1 and "follower" in ctl.driven
        assert collisions == 0 and ctl.counters.guarded > 0
        gap = sim.vehicle.getLanePosition("leader") - 5.0 - sim.vehicle.getLanePosition(
            "follower")
        assert 0.0 < gap < 30.0 and sim.vehicle.getSpeed("follower") < 0.5
    finally:
        sim.close()


def test_crossing_traffic_counts_only_when_imminent():
    cfg = GuardConfig()
    far = cars([[0, 0], [40, 0]], [0, np.pi / 2], [15, 8])  # crossing 40 m ahead
    gap, _ = leader_ahead(_tokens(far), 0.3)
    assert 30.0 < gap[0] < 40.0  # without the filter: an obstacle
    gap, _ = leader_ahead(_tokens(far), 0.3, cfg)
    assert np.isinf(gap[0])  # beyond 15 m/s · 1 s + 5 m: ignored
    near = cars([[0, 0], [15, 0]], [0, np.pi / 2], [15, 8])  # crossing 15 m ahead
    gap, _ = leader_ahead(_tokens(near), 0.3, cfg)
    assert gap[0] < 15.0
    same = cars([[0, 0], [40, 0]], [0, 0.3], [15, 8])  # a leader, slightly turned
    gap, _ = leader_ahead(_tokens(same), 0.3, cfg)
    assert 34.0 < gap[0] < 36.0


def test_signals_that_say_stop_are_stopped_leaders_in_sumo():
    from kigras_sumo.sumo.world import _stop_line

    assert _stop_line([("C", 3, 40.0, "r")], 15.0, 4.5) == 40.0
    assert np.isinf(_stop_line([("C", 3, 40.0, "G")], 15.0, 4.5))
    assert _stop_line([("C", 3, 60.0, "y")], 15.0, 4.5) == 60.0  # 50 m needed at 2.25 m/s²
    assert np.isinf(_stop_line([("C", 3, 30.0, "y")], 15.0, 4.5))  # too late: go on
    assert np.isinf(_stop_line([], 15.0, 4.5))


def test_a_sumo_leader_whose_centre_is_behind_is_no_leader():
    """SUMO lists a car overlapping a truck's back as the truck's leader (gap −14 m) while
    the car's tokens have the truck ahead: with both rules, each waited for the other."""
    from sumo_helpers import sumo_on

    from kigras_sumo.sumo.world import lane_leaders, read_agents

    with sumo_on("freeway", "--lateral-resolution", "0.8") as (sim, _):
        sim.route.add("r", ["AB", "BC", "CD"])
        sim.vehicletype.copy("DEFAULT_VEHTYPE", "truck")
        sim.vehicletype.setLength("truck", 12.0)
        sim.vehicle.add("car", "r", departLane="0", departPos="600", departSpeed="0")
        sim.vehicle.add("truck", "r", typeID="truck", departLane="1", departPos="606",
                        departSpeed="0")
        sim.vehicle.add("ahead", "r", departLane="0", departPos="660", departSpeed="0")
        sim.simulationStep()
        x, y = sim.vehicle.getPosition("car")
        for _ in range(3):  # the truck's front 6.6 m ahead of the car's, in its lane
            sim.vehicle.moveToXY("car", "", -1, x, y, 90.0, keepRoute=2)
            sim.vehicle.moveToXY("truck", "", -1, x + 6.6, y, 90.0, keepRoute=2)
            sim.simulationStep()
        assert sim.vehicle.getLeader("truck", 200.0)[0] == "car"  # SUMO's view
        live = read_agents(sim, {})
        index = {v: i for i, v in enumerate(live.ids)}
        gap, _ = lane_leaders(sim, ["truck", "car"], live.world, index)
        assert 35.0 < gap[0] < 50.0  # the truck follows the car ahead, not the one behind
        assert 40.0 < gap[1] < 60.0  # the car's own leader is untouched


def test_the_guard_in_sumo_waits_at_a_red_light():
    import libsumo as sim

    from kigras_sumo.sumo.controller import attach
    from kigras_sumo.sumo.run import COLLISIONS

    sim.start(["sumo", "-n", str(ROOT / "networks/intersection/intersection.net.xml"),
               "--step-length", "0.1", "--no-step-log", "true", "--no-warnings", "true",
               *COLLISIONS])
    ctl = None
    try:
        links = len(sim.trafficlight.getRedYellowGreenState("C"))
        sim.trafficlight.setRedYellowGreenState("C", "r" * links)  # red for ever
        sim.route.add("r", ["EC", "CW"])
        sim.vehicle.add("car", "r", departPos="60", departSpeed="10", departLane="1")
        ctl = attach(sim, _full_throttle_model(), ids="car", guard=GuardConfig(),
                     sampling=GREEDY, junctions="kigras")
        for _ in range(300):
            sim.simulationStep()
        assert "car" in ctl.driven and sim.vehicle.getRoadID("car") == "EC"
        to_line = sim.lane.getLength("EC_1") - sim.vehicle.getLanePosition("car")
        assert 0.0 < to_line < 10.0 and sim.vehicle.getSpeed("car") < 0.5
    finally:
        if ctl is not None:
            ctl.detach()  # libsumo keeps listeners across close() and start()
        sim.simulationStep()
        sim.close()


def test_of_two_angled_cars_side_by_side_only_the_one_behind_waits():
    # B beside A, 1.5 m behind its centre, angled 20° towards it: B's nose reaches into
    # A's corridor. A (ahead) goes on; B waits for A. (Both waiting deadlocked queues.)
    a_first = cars([[0, 0], [-1.5, 2.4]], [0, -0.35], [0, 0])
    gap, _ = leader_ahead(_tokens(a_first), 0.3, GuardConfig())
    assert np.isinf(gap[0])
    b_first = cars([[-1.5, 2.4], [0, 0]], [-0.35, 0], [0, 0])
    gap, _ = leader_ahead(_tokens(b_first), 0.3, GuardConfig())
    assert gap[0] < 1.0


def test_a_batch_guarded_on_two_threads_is_guarded_as_in_one_pass():
    from kigras_sumo.guard import SPLIT_ROWS, guard_rows, hard_lateral, own_rules

    rng = np.random.default_rng(0)
    n = 2 * SPLIT_ROWS + 7
    ts = crowd(n, rng, 0.2)
    logits = torch.randn(n, len(VOCAB), generator=torch.Generator().manual_seed(0))
    leaders = (rng.uniform(2, 80, n), rng.uniform(0, 20, n))
    threads = torch.get_num_threads()
    try:
        torch.set_num_threads(2)
        split = guard_logits(logits, ts, GuardConfig(), VOCAB, leaders)
    finally:
        torch.set_num_threads(threads)
    whole = guard_rows(logits, ts, GuardConfig(), VOCAB, leaders)
    assert torch.equal(split[0], whole[0]) and torch.equal(split[1], whole[1])
    assert 0 < torch.isinf(whole[0]).float().mean() < 1  # the guard had work to do
    # the hard lateral rules computed apart (as the second look reuses them): the same
    hard = hard_lateral(ts, GuardConfig(), VOCAB)  # route keeping's rows by their segments
    assert hard is not None and bool(hard.any())
    from kigras_sumo.route_guard import _reach, route_segments

    counts = route_segments(ts, _reach(ts, 1.6, 1.5)).mask.sum(1).numpy()
    assert (np.argsort(counts, kind="stable") != np.arange(n)).any()  # a real reordering
    own = own_rules(ts, GuardConfig(), VOCAB)
    again = guard_logits(logits, ts, GuardConfig(), VOCAB, leaders, own=own)
    assert torch.equal(again[0], whole[0])
    try:  # with ``own``: blocks by the yaw rates the hard rules leave open, on two threads
        torch.set_num_threads(2)
        split_own = guard_logits(logits, ts, GuardConfig(), VOCAB, leaders, own=own)
    finally:
        torch.set_num_threads(threads)
    assert torch.equal(split_own[0], whole[0]) and torch.equal(split_own[1], whole[1])


def test_near_a_diverge_the_lanes_two_changes_from_the_route_are_off_it():
    from sumo_helpers import sumo_on

    from kigras_sumo.sumo.world import strategic_off

    with sumo_on("freeway") as (sim, _):
        sim.route.add("exit", ["AB", "BC", "CR2"])  # only BC_0 leads to the off-ramp CR2
        sim.vehicle.add("early", "exit", departLane="0", departPos="10", departSpeed="20")
        sim.vehicle.add("late", "exit", departLane="0", departPos="10", departSpeed="20")
        sim.simulationStep()
        sim.vehicle.moveTo("early", "BC_3", 100.0)  # 656 m of BC left
        sim.vehicle.moveTo("late", "BC_3", 500.0)  # 256 m left
        sim.simulationStep()
        assert strategic_off(sim, "early", 150.0) == ["BC_5"]  # 5 changes · 150 m > 656 m
        assert strategic_off(sim, "late", 150.0) == ["BC_2", "BC_3", "BC_4", "BC_5"]


def test_a_car_cutting_in_ahead_is_a_leader_before_it_is_in_the_lane():
    # ego at 25 m/s; 12 m ahead in the next lane (3.2 m left), a car at 18 m/s
    def gap(heading: float, cfg=GuardConfig()) -> float:
        world = cars([[0, 0], [12, 3.2]], [0, heading], [25, 18])
        return float(leader_ahead(_tokens(world), cfg.corridor_m, cfg)[0][0])
    cut_in = -np.arcsin(1.8 / 18)  # 1.8 m/s towards the ego's lane: in it within 1 s
    assert np.isfinite(gap(cut_in)) and gap(cut_in) < 8.0
    assert np.isinf(gap(0.0))  # keeping its lane
    assert np.isinf(gap(-cut_in))  # moving away
    assert np.isinf(gap(-np.arcsin(0.5 / 18)))  # drifting: not in the corridor within 1 s
    assert np.isinf(gap(cut_in, GuardConfig(cut_in_s=0.0)))  # the rule off


def test_an_action_surely_kept_is_one_the_whole_mask_leaves_open():
    # the second look checks the drawn action alone first; where that says "kept", the
    # whole mask must agree — on a crowd with leaders, the fence off, every rule on
    from kigras_sumo.guard import guard_mask, own_rules, surely_kept

    rng = np.random.default_rng(3)
    n = 150
    ts = crowd(n, rng, 0.3)
    leaders = (rng.uniform(2, 80, n), rng.uniform(0, 20, n))
    cfg = GuardConfig()
    own = own_rules(ts, cfg, VOCAB)
    unsafe = guard_mask(ts, cfg, VOCAB, leaders, own=own)
    for seed in range(4):  # random actions: most of them removed
        act = torch.randint(len(VOCAB), (n,), generator=torch.Generator().manual_seed(seed))
        sure = surely_kept(ts, cfg, VOCAB, act, own, leaders)
        assert not unsafe[sure, act[sure]].any()  # never "kept" where the mask removes it
    # actions the mask leaves open (as the first look's draws are): in this dense crowd a
    # fifth found without it (every yaw rate conflicts for many; 266 of 279 in the city)
    ok = torch.multinomial((~unsafe).float(), 1, generator=torch.Generator().manual_seed(9))[:, 0]
    sure = surely_kept(ts, cfg, VOCAB, ok, own, leaders)
    assert 0.1 < sure.float().mean() and not unsafe[sure, ok[sure]].any()


def test_steering_counted_at_the_open_yaw_rates_only_equals_all_of_them_counted():
    from kigras_sumo.guard import _open_counts, hard_lateral
    from kigras_sumo.side_guard import box_shapes, steering_counts

    ts = crowd(90, np.random.default_rng(5), 0.3)
    hard = hard_lateral(ts, GuardConfig(), VOCAB)
    assert hard is not None and 0 < hard.float().mean() < 1  # some open, some not
    w = VOCAB.yaw_rate_values
    full = steering_counts(ts, w, 0.2).float().masked_fill(hard, float("inf"))
    assert torch.equal(_open_counts(ts, w, 0.2, box_shapes(ts), hard), full)
    assert bool((full[~hard] > 0).any())  # conflicts among the open ones
