"""An optional safety guard: Krauss's safe speed as a ceiling on the learned acceleration.

The learned model proposes, the guard disposes: before sampling, every action whose
acceleration would take the vehicle above the speed from which it can still stop behind
what is ahead of it (SUMO's Krauss safe speed,
``v_safe = −b·τ + √((b·τ)² + v_lead² + 2·b·(gap − min_gap))``) is removed; when nothing
is left, the strongest braking remains. Its lateral half, route keeping
(``keep_route``, :mod:`kigras_sumo.route_guard`), removes the yaw rates that would take
the front bumper off the vehicle's route within 1.5 s and caps the speed before bends.
A vehicle standing (< 0.5 m/s) where it could go (safe speed ≥ 3 m/s) is made to go: the
model's standing-predicts-standing habit otherwise leaves it there (``restart_*``). The
same habit at low speed — slow predicts slow — made a queue drain at a fifth of SUMO's
rate, its cars creeping at 0.5 m/s² behind leaders that drove off (I-80 drivers pull away
at 1.5 m/s²): below 10 m/s, with a safe speed 2 m/s or more above its own, a vehicle
accelerates at 1.5 m/s² or more (``keep_up_*``; ``tools/probe_discharge.py``) — unless
crossing, oncoming or merging traffic is near (:func:`traffic_near`); in SUMO only, where
the leaders along the lanes are known.

"What is ahead" is read from the very token set the model sees (its frame, its agents,
within its 50 m — at 19 m/s a stopped car 50 m ahead is about the last one it can still
stop for at 4.5 m/s²; in SUMO the leader along the vehicle's lanes is added, see
:func:`guard_logits`):
of the boxes, vehicles or pedestrians, whose extent in the target's frame overlaps the
target's lane corridor (its half-width plus a margin) in front of it, the one with the
lowest safe speed behind it (a nearer, faster one must not hide a standing one); that
box's speed along the target's heading is the leader speed (0 if it comes towards the
target).
Boxes are taken by their axis-aligned extent in the target's frame; one heading well
away from the target (crossing, turning, oncoming) counts only when it is imminent —
without that filter guarded cars at a junction wait for each other (measured: 96 of 111
still standing after an hour at the intersection).

The guard is off by default (realism studies measure the model as it is); ``kigras-sumo
run --guard`` turns it on, and the summary says how often it had to intervene.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from kigras_sumo.actions import ActionVocab
from kigras_sumo.constants import DT_MODEL
from kigras_sumo.lane_fence import fence_mask
from kigras_sumo.lane_line import line_mask
from kigras_sumo.leaders import leader_ahead, red_ahead, safe_speed, traffic_near
from kigras_sumo.parallel import SPLIT_ROWS, row_blocks, row_workers, thread_map
from kigras_sumo.route_guard import curve_speed, off_route
from kigras_sumo.side_guard import box_shapes, steering_counts
from kigras_sumo.tokens import TokenSet


@dataclass(frozen=True)
class GuardConfig:
    """decel: braking both follower and leader can apply, m/s² (SUMO's default 4.5);
    reaction_s: the follower's reaction time, s (one decision); min_gap: the standstill
    gap kept, m; corridor_m: lateral margin beyond both half-widths, m."""

    decel: float = 4.5
    reaction_s: float = DT_MODEL
    min_gap: float = 1.0
    corridor_m: float = 0.3
    same_direction_deg: float = 45.0  # boxes heading further away than this from ours …
    imminent_s: float = 1.0  # … count only within speed · imminent_s + 5 m (crossing)
    keep_route: bool = True  # route keeping (kigras_sumo.route_guard): the lateral half
    route_margin_m: float = 1.6  # front bumper within this of a route centre line …
    route_heading_deg: float = 60.0  # … running within this of the vehicle's heading …
    route_horizon_s: float = 1.5  # … at every 0.5 s while the yaw rate is held this long
    route_tolerance_m: float = 0.1  # off the route already: the least-violating yaw rates
    curve_lateral_accel: float = 3.0  # bends of the route taken at most this, m/s² …
    curve_decel: float = 2.0  # … slowing for them at most this, m/s² (keep_route only)
    steer_clear: bool = True  # no yaw rate that meets another box within 1 s …
    steer_margin_m: float = 0.2  # … closer than this (kigras_sumo.side_guard)
    min_turn_radius_m: float = 4.5  # no yaw rate above speed / this (no turning on the spot)
    restart_below: float = 0.5  # standing (below this, m/s) where it could go at …
    restart_clear: float = 3.0  # … this safe speed (m/s) or more (≥ 3.5 m to a stopped car)
    keep_up_accel: float = 1.5  # slower than keep_up_below (m/s) with a safe speed ≥ …
    keep_up_margin: float = 2.0  # … this much above its own (m/s): no acceleration below
    keep_up_below: float = 10.0  # … keep_up_accel (m/s²); 0 turns the rule off
    lane_fence: bool = True  # where the carriageway is known (SUMO): stay on it (lane_fence)
    lane_line: bool = True  # … and slow, not over the lane line into a car beside (lane_line)
    cut_in_s: float = 1.0  # a box moving into the corridor within this is a leader (0: off)
    second_look: bool = True  # learned neighbours by their chosen actions (joint_guard)
    far_view_m: float = 120.0  # SUMO: boxes ahead beyond the tokens to this (far_view; 0 off)

    def __post_init__(self) -> None:
        if not (self.decel > 0 and self.reaction_s > 0 and self.min_gap >= 0
                and self.corridor_m >= 0 and 0 <= self.same_direction_deg <= 180
                and self.imminent_s >= 0):
            raise ValueError("GuardConfig: decel, reaction_s > 0; min_gap, corridor_m, "
                             "imminent_s ≥ 0; 0 ≤ same_direction_deg ≤ 180")
        if not (self.route_margin_m > 0 and 0 < self.route_heading_deg <= 180
                and self.route_horizon_s >= DT_MODEL and self.route_tolerance_m >= 0
                and self.curve_lateral_accel > 0 and self.curve_decel > 0
                and self.restart_below >= 0 and self.restart_clear > 0
                and self.min_turn_radius_m >= 0 and self.keep_up_accel >= 0
                and self.keep_up_margin > 0 and self.keep_up_below >= 0
                and self.cut_in_s >= 0 and self.far_view_m >= 0):
            raise ValueError("GuardConfig: route_margin_m > 0, 0 < route_heading_deg ≤ 180, "
                             f"route_horizon_s ≥ {DT_MODEL}, route_tolerance_m ≥ 0, curve_* > 0, "
                             "restart_below ≥ 0, restart_clear > 0, min_turn_radius_m ≥ 0, "
                             "keep_up_accel ≥ 0, keep_up_margin > 0, keep_up_below ≥ 0, "
                             "cut_in_s ≥ 0, far_view_m ≥ 0")


BLOCK_ROWS = 160  # targets per pass at most: the rules' (block, yaw rates, boxes, steps)
# tensors, each block padded to its own busiest row, against a fixed cost of every pass
# (their hundreds of small operations). Measured on the 405-car capture of bench_cosim's
# city, one thread, heap retained (allocator.py), the first look's mask: blocks of 64 by
# boxes 44 ms, of 128 37, all in one 35; of 135 by the yaw rates left open 32 (the same masks)


def guard_logits(logits: torch.Tensor, ts: TokenSet, cfg: GuardConfig,
                 vocab: ActionVocab = ActionVocab(),
                 leaders: tuple[np.ndarray, np.ndarray] | None = None,
                 fence: tuple[np.ndarray, ...] | None = None,
                 own: OwnRules | None = None) -> tuple[torch.Tensor, torch.Tensor]:
    """:func:`guard_rows` (see there) of a batch: :func:`apply_mask` of
    :func:`guard_mask`."""
    return apply_mask(logits, guard_mask(ts, cfg, vocab, leaders, fence, own))


def guard_mask(ts: TokenSet, cfg: GuardConfig, vocab: ActionVocab = ActionVocab(),
               leaders: tuple[np.ndarray, np.ndarray] | None = None,
               fence: tuple[np.ndarray, ...] | None = None,
               own: OwnRules | None = None) -> torch.Tensor:
    """(B, A) bool on the CPU, the actions the guard removes (:func:`unsafe_rows`), BLOCK_ROWS
    targets at a time, the blocks spread over torch's threads (each target's rules see
    only its own row: the same result as one pass). The rules read the tokens, ``leaders``
    and ``fence``, never the model's logits: a caller may compute them while the model
    runs (:func:`~kigras_sumo.parallel.beside_map`)."""
    # rows in order of their work: a block pads to its busiest row — the yaw rates the hard
    # rules leave open, the steering's (known with ``own``), else the boxes
    work = ts.agent_mask.sum(1) if own is None or own.hard is None else (~own.hard).sum(1)
    return _in_blocks(lambda r: unsafe_rows(
        ts.rows(r), cfg, vocab, take_rows(leaders, r), take_rows(fence, r),
        None if own is None else own.rows(r)), np.argsort(np.asarray(work), kind="stable"))


def apply_mask(logits: torch.Tensor, unsafe: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """``logits`` (B, A) with the ``unsafe`` (B, A bool) actions set to −inf, and the
    probability mass (B,) the model had put on them."""
    unsafe = unsafe.to(logits.device)  # where, not a product or masked_fill: the same
    # values in less time on the CPU (405 × 3,969: 1.5 → 1.2 and 2.3 → 1.1 ms)
    removed = torch.where(unsafe, torch.softmax(logits.float(), -1), 0.0).sum(-1)
    return torch.where(unsafe, float("-inf"), logits), removed


def hard_lateral(ts: TokenSet, cfg: GuardConfig, vocab: ActionVocab = ActionVocab(),
                 fence: tuple[np.ndarray, ...] | None = None) -> torch.Tensor | None:
    """(B, J) bool, the yaw rates the hard lateral rules remove — the carriageway fence
    (``fence`` as :func:`guard_rows`') and route keeping among the yaw rates the fence
    leaves open (it never removes all of those: the fence alone where it leaves none);
    None: both off. With the fence's lane-line columns, the lane line in slow traffic too
    (:mod:`kigras_sumo.lane_line`; the fence alone where the two leave none). They read
    the target, the map and the others' places, not their velocities: the second look
    (:mod:`kigras_sumo.joint_guard`) reuses them. Each rule runs on the whole batch
    (route keeping blocks its rows itself, in order of their open yaw rates and route
    segments)."""
    w = vocab.yaw_rate_values
    speed = ts.agent_velocity[:, 0, 0].astype(np.float64)
    fenced = (fence_mask(*fence[:4], speed, w)
              if fence is not None and cfg.lane_fence else None)
    if fenced is not None and cfg.lane_line and len(fence) > 4:
        both = fenced | line_mask(ts, fence[4], fence[5], fence[2], speed, w)
        fenced = torch.where(both.all(-1, keepdim=True), fenced, both)
    off = (off_route(ts, w, cfg.route_margin_m, cfg.route_heading_deg, cfg.route_horizon_s,
                     cfg.route_tolerance_m, None if fenced is None else ~fenced.numpy())
           if cfg.keep_route else None)
    return _either(fenced, off)  # route keeping leaves some of the fence's open ones


@dataclass(frozen=True)
class OwnRules:
    """What the rules read from the target and the map alone, not from the other boxes —
    the same in both looks (the second changes the others' velocities only)."""

    hard: torch.Tensor | None  # (B, J) bool, the hard lateral rules' yaw rates (hard_lateral)
    curve: np.ndarray | None  # (B,) m/s, the speed before the route's bends (None: off)

    def rows(self, rows) -> OwnRules:
        """Those ``rows`` (ints or slice) of each."""
        return OwnRules(None if self.hard is None else self.hard[rows],
                        None if self.curve is None else self.curve[rows])


def own_rules(ts: TokenSet, cfg: GuardConfig, vocab: ActionVocab = ActionVocab(),
              fence: tuple[np.ndarray, ...] | None = None) -> OwnRules:
    """:class:`OwnRules` of the batch: :func:`hard_lateral` and the curve speed."""
    return OwnRules(hard_lateral(ts, cfg, vocab, fence), _curve(ts, cfg))


def _curve(ts: TokenSet, cfg: GuardConfig) -> np.ndarray | None:
    """(B,) m/s, :func:`~kigras_sumo.route_guard.curve_speed` (None: route keeping off)."""
    return (curve_speed(ts, cfg.curve_lateral_accel, cfg.curve_decel) if cfg.keep_route
            else None)


def _in_blocks(fn, order: np.ndarray) -> torch.Tensor | None:
    """``fn(rows)`` (a tensor of those rows, or None: rules off) of the batch's rows taken
    in ``order`` (B,) int, in even blocks of at most BLOCK_ROWS, as many as a multiple of
    the threads they are spread over (:func:`~kigras_sumo.parallel.thread_map`; one call
    where the batch is small), put back in batch order."""
    n = len(order)
    workers = row_workers(n, SPLIT_ROWS)
    count = workers * -(-n // (BLOCK_ROWS * workers)) if n else 1
    parts = thread_map(fn, [order[r] for r in row_blocks(n, max(-(-n // count), 1))] or [order],
                       workers)
    return None if parts[0] is None else torch.cat(parts)[np.argsort(order)]


def take_rows(arrays: tuple[np.ndarray, ...] | None, rows) -> tuple[np.ndarray, ...] | None:
    """Those ``rows`` (slice, ints or mask) of each per-target array of the guard's
    ``leaders`` or ``fence`` (None: none)."""
    return None if arrays is None else tuple(a[rows] for a in arrays)


def guard_rows(logits: torch.Tensor, ts: TokenSet, cfg: GuardConfig,
               vocab: ActionVocab = ActionVocab(),
               leaders: tuple[np.ndarray, np.ndarray] | None = None,
               fence: tuple[np.ndarray, ...] | None = None,
               own: OwnRules | None = None) -> tuple[torch.Tensor, torch.Tensor]:
    """Logits (B, A) with the unsafe actions (:func:`unsafe_rows`) set to −inf, and the
    probability mass (B,) the model had put on them (0 where the guard left the choice
    alone), all rows in one pass."""
    return apply_mask(logits, unsafe_rows(ts, cfg, vocab, leaders, fence, own))


def unsafe_rows(ts: TokenSet, cfg: GuardConfig, vocab: ActionVocab = ActionVocab(),
                leaders: tuple[np.ndarray, np.ndarray] | None = None,
                fence: tuple[np.ndarray, ...] | None = None,
                own: OwnRules | None = None) -> torch.Tensor:
    """(B, A) bool, the actions the guard removes — never all of a row's.

    ``leaders``: more (gap (B,) m, speed (B,) m/s) leaders known by other means — in SUMO,
    the leader along the vehicle's lanes beyond the tokens' 50 m, red lights, give-way
    lines; the slower safe speed of the two rules. ``fence``: (room left, room right,
    heading to the lane, lane curvature) (B,) each, m, m, rad and 1/m, where the
    carriageway is known, optionally with the room to the lane's left and right lines
    (m; :mod:`kigras_sumo.lane_line`)
    (:mod:`kigras_sumo.lane_fence`; inf room: none) — it wins over route keeping when
    together they would leave nothing; steering clear chooses among what those two
    leave (:func:`_lateral`). ``own``: :func:`own_rules` of these rows if computed."""
    v = ts.agent_velocity[:, 0, 0].astype(np.float64)
    shapes = box_shapes(ts)  # every rule's view of the boxes, computed once
    if own is None:
        own = OwnRules(hard_lateral(ts, cfg, vocab, fence), _curve(ts, cfg))
    # the rules per acceleration (B, Na) and per yaw rate (B, Nw), met once in (B, Na, Nw)
    per_accel = _longitudinal(ts, v, cfg, vocab, leaders, shapes, own.curve,
                              torch.as_tensor(vocab.accel_values)[None])
    # met in numpy: torch 2.13's boolean operations on the CPU take several times as long
    unsafe = _turning_on_the_spot(v, cfg, vocab).numpy().reshape(len(v), vocab.num_accel, -1)
    unsafe |= per_accel.numpy()[:, :, None]
    lateral = _lateral(ts, cfg, vocab, shapes, own.hard)
    if lateral is not None:
        unsafe |= lateral.numpy()[:, None, :]
    unsafe = unsafe.reshape(len(v), -1)  # action id = accel index · num_yaw_rate + yaw index
    # rules that leave nothing (steering back needs a turn the speed does not allow):
    # brake hard, straight on
    stop = int(vocab.token(0, int(np.abs(vocab.yaw_rate_values).argmin())))
    unsafe[:, stop] &= ~unsafe.all(-1)
    return torch.from_numpy(unsafe)


def surely_kept(ts: TokenSet, cfg: GuardConfig, vocab: ActionVocab, act: torch.Tensor,
                own: OwnRules, leaders: tuple[np.ndarray, np.ndarray] | None = None
                ) -> torch.Tensor:
    """(B,) bool: where :func:`unsafe_rows` (with ``leaders`` and ``own``) surely leaves
    the action ``act`` (B,) open — its acceleration within the longitudinal rules, no
    turning on the spot, its yaw rate outside ``own.hard`` and without a steering conflict
    (counts are ≥ 0: a yaw rate with none is among the fewest). Computed at that yaw rate
    (and straight on) alone; where False, only the whole mask can tell (measured on 500
    city cars: the second look's whole masks for 279 targets 51 ms, one thread)."""
    v = ts.agent_velocity[:, 0, 0].astype(np.float64)
    shapes = box_shapes(ts)
    rows = torch.arange(len(act))
    i, j = act // vocab.num_yaw_rate, act % vocab.num_yaw_rate  # accel, yaw-rate index
    ok = ~_longitudinal(ts, v, cfg, vocab, leaders, shapes, own.curve,
                        torch.as_tensor(vocab.accel_values)[i][:, None])[:, 0]
    ok &= ~_turning_on_the_spot(v, cfg, vocab)[rows, act]
    if own.hard is not None:
        ok &= ~own.hard[rows, j]
    if cfg.steer_clear:
        w = vocab.yaw_rate_values
        pair = np.stack([w[j.numpy()], np.full(len(j), w[np.abs(w).argmin()])], 1)  # (B, 2)
        ok &= steering_counts(ts, pair, cfg.steer_margin_m, shapes, straight=1)[:, 0] == 0
    return ok


def _longitudinal(ts: TokenSet, v: np.ndarray, cfg: GuardConfig, vocab: ActionVocab,
                  leaders: tuple[np.ndarray, np.ndarray] | None,
                  shapes: tuple[np.ndarray, ...], curve: np.ndarray | None,
                  accel: torch.Tensor | None = None) -> torch.Tensor:
    """(B, A) bool: accelerations above the safe speed (leaders, bends: ``curve`` (B,)
    m/s, :func:`_curve`), and — standing where it could go — the ones that keep it
    standing. ``accel`` (B, 1) or (1, Na) m/s² (float64): these accelerations tested
    instead of every action's, (B, 1) or (B, Na)."""
    gap, v_lead = leader_ahead(ts, cfg.corridor_m, cfg, shapes)
    clear = safe_speed(gap, v_lead, cfg)  # behind what stands or drives ahead
    if leaders is not None:
        clear = np.minimum(clear, safe_speed(*leaders, cfg))
    v_safe = clear if curve is None else np.minimum(clear, curve)  # … and before bends
    a_max = (v_safe - v) / DT_MODEL  # (B,) m/s², inf = free road
    if accel is None:  # (1, A): action id = accel index · num_yaw_rate + yaw-rate index
        accel = torch.as_tensor(vocab.accel_values).repeat_interleave(vocab.num_yaw_rate)[None]
    unsafe = accel > torch.as_tensor(a_max)[:, None]
    unsafe &= accel > float(vocab.accel_values.min())  # the strongest braking always remains
    # standing with the way clear: go (behaviour cloning learned that standing predicts
    # standing — from rest on a free road 66 % of its rollouts still stand after 10 s);
    # a bend ahead slows the start, it does not forbid it (a roundabout's entry: 4.6 m/s)
    smallest_go = float(vocab.accel_values[vocab.accel_values > 0].min())
    # red or yellow ahead: in the tokens alone; in SUMO its stop lines are among the
    # ``leaders`` already, and the tokens would hold a car inside the junction whose own
    # lane turned red (measured at the arterial: such cars stood there and locked it)
    held = red_ahead(ts) if leaders is None else np.zeros(len(v), bool)
    restart = torch.as_tensor((v < cfg.restart_below) & (clear >= cfg.restart_clear)
                              & (a_max >= smallest_go) & ~held)
    unsafe |= restart[:, None] & (accel <= 0.0)
    # slow where it could be faster: pull away (the same habit at speed — a queue's cars
    # crept behind leaders that drove off, and the queue drained at a fifth of SUMO's rate)
    # only where the leaders along the lanes are known (SUMO): from the tokens alone
    # (NGSIM rollouts) it cost realism — meta 0.722 → 0.713, collisions 4.7 → 5.3 %
    brisk = vocab.accel_values[vocab.accel_values >= cfg.keep_up_accel - 1e-9]
    if leaders is None or not len(brisk):
        return unsafe
    floor = float(brisk.min())  # the gentlest acceleration the rule leaves
    keep_up = torch.as_tensor((v < cfg.keep_up_below) & (clear >= v + cfg.keep_up_margin)
                              & (a_max >= floor) & ~held
                              & ~traffic_near(ts, cfg, shapes=shapes))
    return unsafe | (keep_up[:, None] & (accel < floor))


def _lateral(ts: TokenSet, cfg: GuardConfig, vocab: ActionVocab,
             shapes: tuple[np.ndarray, ...], hard: torch.Tensor | None
             ) -> torch.Tensor | None:
    """(B, J) bool, the yaw rates removed (never all; None: every lateral rule off). First
    the hard rules ``hard`` (:func:`hard_lateral`: the carriageway fence and route
    keeping), then, of the yaw rates they leave, all but those with the fewest steering
    conflicts (:func:`~kigras_sumo.side_guard.steering_counts`). Before, steering clear
    was dropped as a whole when what it left and what the hard rules left did not meet —
    measured on the freeway: a learned car reaching 0.2 m into the next lane in front of
    a car closing at 13 m/s had to steer right harder than the fence's heading cap
    allowed, the fence won, and the car drifted on into that lane (and was hit)."""
    if not cfg.steer_clear:
        return hard
    count = _open_counts(ts, vocab.yaw_rate_values, cfg.steer_margin_m, shapes, hard)
    side = count > count.min(-1, keepdim=True).values
    return side if hard is None else hard | side


def _open_counts(ts: TokenSet, w: np.ndarray, margin_m: float, shapes: tuple[np.ndarray, ...],
                 hard: torch.Tensor | None) -> torch.Tensor:
    """(B, J) float, the steering conflicts of the yaw rates ``w`` (J,) the hard rules leave
    open (inf where ``hard`` (B, J) removes them), computed for those only (and straight
    on): a target's count at a yaw rate does not depend on the others computed with it
    (:func:`~kigras_sumo.side_guard.steering_counts`). Measured on 500 city cars: the hard
    rules leave 9 of the 63 open on average, 22 at most."""
    if hard is None:
        return steering_counts(ts, w, margin_m, shapes).float()
    m = max(int((~hard).sum(1).max()), 1)
    cols = torch.argsort(hard.to(torch.int8), dim=1, stable=True)[:, :m]  # the open first
    wanted = np.concatenate([w[cols.numpy()], np.full((len(cols), 1), w[np.abs(w).argmin()])],
                            1)  # (B, m + 1), straight on last
    found = steering_counts(ts, wanted, margin_m, shapes, straight=m)[:, :m].float()
    found = found.masked_fill(torch.gather(hard, 1, cols), float("inf"))
    return torch.full(hard.shape, float("inf")).scatter_(1, cols, found)


def _either(first: torch.Tensor | None, second: torch.Tensor | None) -> torch.Tensor | None:
    """Two (B, J) masks together (None: a rule that is off)."""
    if first is None or second is None:
        return second if first is None else first
    return first | second


def _turning_on_the_spot(v: np.ndarray, cfg: GuardConfig, vocab: ActionVocab) -> torch.Tensor:
    """(B, A) bool: actions whose yaw rate exceeds the faster of the speeds at the start
    and end of the step over ``min_turn_radius_m`` (+ half a yaw-rate bin) — CTRA turns a
    standing car on the spot, a car cannot (measured: queued learned cars turned 12–34°
    while standing and blocked the lane beside)."""
    if not cfg.min_turn_radius_m:
        return torch.zeros(len(v), len(vocab), dtype=torch.bool)
    a = vocab.accel_values  # action id = accel index · num_yaw_rate + yaw-rate index
    fastest = np.maximum(v[:, None], v[:, None] + a[None] * DT_MODEL).clip(min=0.0)  # (B, Na)
    half_bin = 0.5 * (vocab.yaw_rate_max - vocab.yaw_rate_min) / (vocab.num_yaw_rate - 1)
    limit = fastest / cfg.min_turn_radius_m + half_bin
    turn = np.abs(vocab.yaw_rate_values)[None, None] > limit[..., None]  # (B, Na, Nw)
    return torch.as_tensor(turn.reshape(len(v), -1))
