import numpy as np
import pytest
import torch

from kigras_sumo.actions import ActionVocab
from kigras_sumo.data.carfollowing import FollowingPair, pair_scene
from kigras_sumo.guard import GuardConfig, guard_logits
from kigras_sumo.joint_guard import (
    both_looks,
    planned_velocity,
    second_look,
    slot_rows_of,
    subset_guard,
    with_plans,
)
from kigras_sumo.sampling import SamplingConfig, sample
from kigras_sumo.tokens import StaticMap, WorldState, build_tokens
from kigras_sumo.types import AgentType

VOCAB = ActionVocab()


def test_a_plan_is_the_mean_velocity_of_the_action_held():
    state = np.array([[0.0, 0.0, np.pi / 2, 10.0]])
    np.testing.assert_allclose(planned_velocity(state, np.array([[-2.0, 0.0]])),
                               [[0.0, 9.0]], atol=1e-9)  # 10 → 8 m/s over 1 s, heading +y


def _pair_tokens(gap_m: float, speed: float = 15.0):
    """Two learned cars in one lane along +x: row 0 the follower at 0, row 1 the leader
    ``gap_m`` ahead (centres), both at ``speed``."""
    scene = pair_scene(FollowingPair("p", np.zeros(3), np.zeros(3), np.full(3, 50.0),
                                     np.zeros(3), 4.5, 1.8, 4.5, 1.8))
    world = WorldState(xy=np.array([[0.0, 0.0], [gap_m, 0.0]]), yaw=np.zeros(2),
                       speed=np.full(2, speed), length=np.full(2, 4.5),
                       width=np.full(2, 1.8), agent_type=np.full(2, AgentType.VEHICLE, np.int8),
                       valid=np.ones(2, bool))
    ts = build_tokens(world, np.array([0, 1]), StaticMap.build(scene.roadmap),
                      scene.signals[:, 0], scene.routes[[0, 1]])
    state = np.column_stack([world.xy, world.yaw, world.speed])
    return ts, state


def test_plans_replace_the_velocity_of_learned_boxes_only():
    ts, _ = _pair_tokens(20.0)
    rows = slot_rows_of(ts, np.array([0, 1]), 2)
    assert rows[0, 0] == 0 and rows[0, 1] == 1 and rows[1, 1] == 0
    plan = np.array([[15.0, 0.0], [12.5, 1.0]])  # the leader brakes and drifts left
    planned, differs = with_plans(ts, rows, plan, np.zeros(2))
    np.testing.assert_allclose(planned.agent_velocity[0, 1], [12.5, 1.0])  # seen by row 0
    np.testing.assert_allclose(planned.agent_velocity[:, 0], ts.agent_velocity[:, 0])
    assert differs.tolist() == [True, False]  # row 1's neighbour keeps its velocity
    not_learned = with_plans(ts, np.where(rows == 1, -1, rows), plan, np.zeros(2))
    assert not not_learned[1].any()


def test_a_follower_sees_the_leader_brake_it_chose_and_draws_again():
    # 20 m apart (15.5 m gap) at 15 m/s: at constant velocity the follower may keep its
    # speed; the leader chose to brake at 5 m/s², so holding its speed is not safe
    ts, state = _pair_tokens(20.0)
    cfg = GuardConfig()
    logits = torch.zeros(2, len(VOCAB))
    first, _ = guard_logits(logits, ts, cfg, VOCAB)
    straight = int(np.abs(VOCAB.yaw_rate_values).argmin())
    keep = int(VOCAB.token(int(np.abs(VOCAB.accel_values).argmin()), straight))
    brake = int(VOCAB.token(0, straight))
    assert torch.isfinite(first[0, keep])  # the first look lets the follower keep its speed
    act = torch.tensor([keep, brake])
    new, looked, redrawn = second_look(logits, act, ts, slot_rows_of(ts, np.array([0, 1]), 2),
                                       state, subset_guard(cfg, VOCAB),
                                       SamplingConfig(), torch.Generator().manual_seed(0))
    assert (looked, redrawn) == (1, 1) and int(new[1]) == brake
    accel, _ = VOCAB.decode(new[:1].numpy())[0]
    assert accel < 0.0
    # the leader keeping its speed: nothing to look at again
    same, looked, redrawn = second_look(logits, torch.tensor([keep, keep]), ts,
                                        slot_rows_of(ts, np.array([0, 1]), 2), state,
                                        subset_guard(cfg, VOCAB), SamplingConfig())
    assert (looked, redrawn) == (0, 0) and same.tolist() == [keep, keep]


@pytest.mark.parametrize("gap_m", [40.0])
def test_far_apart_the_second_look_changes_nothing(gap_m):
    ts, state = _pair_tokens(gap_m)
    straight = int(np.abs(VOCAB.yaw_rate_values).argmin())
    keep = int(VOCAB.token(int(np.abs(VOCAB.accel_values).argmin()), straight))
    act = torch.tensor([keep, int(VOCAB.token(0, straight))])
    new, looked, redrawn = second_look(torch.zeros(2, len(VOCAB)), act, ts,
                                       slot_rows_of(ts, np.array([0, 1]), 2), state,
                                       subset_guard(GuardConfig(), VOCAB), SamplingConfig())
    assert looked == 1 and redrawn == 0 and torch.equal(new, act)


def test_both_looks_keep_what_the_first_removed_unless_nothing_is_left():
    inf = float("-inf")
    # two accelerations (slower first) × two yaw rates: action = accel · 2 + yaw rate
    first = torch.tensor([[0.0, inf, 0.0, inf], [inf, inf, 0.0, inf], [0.0, inf, inf, inf],
                          [inf, inf, inf, 0.0]])
    second = torch.tensor([[1.0, 2.0, inf, inf], [1.0, 2.0, inf, 3.0], [inf, 2.0, inf, 3.0],
                           [inf, inf, 1.0, inf]])
    out = both_looks(first, second, 2)
    assert out[0].tolist() == [1.0, inf, inf, inf]  # what both leave
    assert torch.equal(out[1], second[1])  # together nothing, the first's fastest the faster
    assert out[2].tolist() == [inf, 2.0, inf, inf]  # … no faster than the first's fastest
    assert torch.equal(out[3], second[3])  # that leaves nothing either: the second alone


def test_a_second_draw_stays_within_the_first_look():
    # the follower's first look leaves one yaw rate only (any acceleration); drawn again
    # after the leader's hard braking, it may not take a yaw rate the first look removed
    ts, state = _pair_tokens(20.0)
    cfg = GuardConfig()
    logits = torch.zeros(2, len(VOCAB))
    straight = int(np.abs(VOCAB.yaw_rate_values).argmin())
    keep = int(VOCAB.token(int(np.abs(VOCAB.accel_values).argmin()), straight))
    brake = int(VOCAB.token(0, straight))
    yaw = torch.as_tensor([VOCAB.decode(np.array([a]))[0][1] for a in range(len(VOCAB))])
    first = logits.masked_fill((yaw != 0.0)[None], float("-inf"))  # straight on only
    for seed in range(5):
        new, looked, redrawn = second_look(
            logits, torch.tensor([keep, brake]), ts, slot_rows_of(ts, np.array([0, 1]), 2),
            state, subset_guard(cfg, VOCAB), SamplingConfig(), torch.Generator().manual_seed(seed),
            VOCAB, first)
        assert redrawn == 1 and float(yaw[new[0]]) == 0.0 and int(new[0]) != keep


def test_a_first_look_computed_beforehand_draws_the_same():
    # the controller computes the first look beside the model (it reads no logits)
    from kigras_sumo.joint_guard import first_look, guarded_sample

    ts, state = _pair_tokens(20.0)
    cfg, rows = GuardConfig(), slot_rows_of(ts, np.array([0, 1]), 2)
    logits = torch.randn(2, len(VOCAB), generator=torch.Generator().manual_seed(3))
    look = first_look(ts, cfg, VOCAB)
    assert look.unsafe.shape == (2, len(VOCAB)) and look.unsafe.any()
    draws = [guarded_sample(logits, ts, cfg, VOCAB, SamplingConfig(),
                            torch.Generator().manual_seed(7), state, rows, first=f)
             for f in (None, look)]
    assert torch.equal(draws[0].actions, draws[1].actions)
    assert (draws[0].guarded, draws[0].looked) == (draws[1].guarded, draws[1].looked)
    masked, _ = guard_logits(logits, ts, cfg, VOCAB)
    assert torch.equal(torch.isinf(masked), look.unsafe)


def test_the_drawn_action_checked_alone_first_changes_no_second_look():
    # second_look with ``keeps`` (the shipped way: the whole mask only where the drawn
    # action alone cannot tell) against without: the same actions and counts, on a crowd
    # of learned cars that does redraw
    from kigras_sumo.guard import apply_mask, own_rules
    from kigras_sumo.joint_guard import first_look, subset_keeps

    rng = np.random.default_rng(2)
    n = 120
    scene = pair_scene(FollowingPair("p", np.zeros(3), np.zeros(3), np.full(3, 50.0),
                                     np.zeros(3), 4.5, 1.8, 4.5, 1.8))
    world = WorldState(xy=np.column_stack([rng.uniform(-100, 300, n), rng.uniform(-4, 4, n)]),
                       yaw=rng.normal(0.0, 0.1, n), speed=rng.uniform(0, 25, n),
                       length=np.full(n, 4.5), width=np.full(n, 1.8),
                       agent_type=np.full(n, AgentType.VEHICLE, np.int8), valid=np.ones(n, bool))
    ts = build_tokens(world, np.arange(n), StaticMap.build(scene.roadmap), scene.signals[:, 0],
                      np.repeat(scene.routes[[0]], n, 0))
    state = np.column_stack([world.xy, world.yaw, world.speed])
    cfg = GuardConfig()
    look, slot_rows = first_look(ts, cfg, VOCAB), slot_rows_of(ts, np.arange(n), n)
    assert torch.equal(look.own.hard, own_rules(ts, cfg, VOCAB).hard)
    redrawn = 0
    for seed in range(3):
        logits = torch.randn(n, len(VOCAB), generator=torch.Generator().manual_seed(seed))
        masked, _ = apply_mask(logits, look.unsafe)
        act = sample(masked, SamplingConfig(), torch.Generator().manual_seed(seed))
        guard = subset_guard(cfg, VOCAB, own=look.own)
        runs = [second_look(logits, act, ts, slot_rows, state, guard, SamplingConfig(),
                            torch.Generator().manual_seed(seed), VOCAB, masked, keeps)
                for keeps in (None, subset_keeps(cfg, VOCAB, None, look.own))]
        assert torch.equal(runs[0][0], runs[1][0]) and runs[0][1:] == runs[1][1:]
        redrawn += runs[0][2]
    assert redrawn > 0
