"""What the guard learns from SUMO beyond the tokens: leaders along the lanes, the lines
to stop at (red lights, give way, lanes that do not lead on), the carriageway's edges and
the lane lines that SUMO's drivers coming from behind cannot see us over."""

from __future__ import annotations

import numpy as np

from kigras_sumo.sumo.right_of_way import approaches, learned_give_way
from kigras_sumo.sumo.world import lane_end, lane_leaders, lateral_room, speed_lookup


def sumo_leaders(sim, vids: list[str], world, index: dict[str, int], route_steps: list | None,
                 decel: float, caches: tuple[dict, dict]) -> tuple[np.ndarray, np.ndarray]:
    """Gap (m) and speed (m/s) of what each of ``vids`` must stop for beyond its tokens:
    its SUMO lane leader, red lights, give-way lines (for SUMO's foes and, by the links,
    for learned ones) and — ``route_steps`` given (each vehicle's current and next route
    edge) — the end of a lane that does not lead on along its route: SUMO's drivers
    wait there. ``caches``: junction links and lane → next edges, kept by the caller."""
    links, leads_to = caches
    give = learned_give_way(sim, approaches(sim, vids, speed_lookup(world, index), links),
                            links)
    for v, step in zip(vids, route_steps or (), strict=False):
        end = lane_end(sim, v, step, leads_to)
        if end < give.get(v, np.inf):
            give[v] = end
    return lane_leaders(sim, vids, world, index, decel=decel, give_way=give)


def carriageway_fence(sim, vids: list[str], widths: list[float], cache: dict
                      ) -> tuple[np.ndarray, ...]:
    """(room left, room right, heading to the lane, lane curvature), (B,) each in m, m,
    rad and 1/m, of the boxes of ``vids`` (``widths`` m) to their carriageway's edges (inf
    where unknown); ``cache``: kept by the caller (:func:`world.lateral_room`)."""
    rows = []
    for v, width in zip(vids, widths, strict=True):
        try:
            rows.append(lateral_room(sim, v, width, cache))
        except Exception:  # noqa: BLE001 - no fence known for this one
            rows.append((np.inf, np.inf, 0.0, 0.0))
    return tuple(np.array(c, dtype=np.float64).reshape(len(vids)) for c in zip(*rows, strict=True))


BLIND_S = 3.0  # a SUMO car closing from behind in the next lane that reaches us within this …
LINE_NEAR_M = 0.3  # … while our box's side is within this of the lane line (or over it)


def blind_sides(sim, vids: list[str], widths: list[float], fence: tuple[np.ndarray, ...],
                learned: set[str], speed_of, lane_widths: dict, within_s: float = BLIND_S
                ) -> tuple[np.ndarray, ...]:
    """``fence`` (:func:`carriageway_fence`'s) with the room on a side cut to the lane line
    (negative: the box is over it) where a car's box reaches within LINE_NEAR_M of that
    line and a SUMO-driven car in the lane beyond, behind it, closes in to reach it within
    ``within_s`` (or is beside it already, as fast) — the fence then steers it back into its
    lane. SUMO's drivers see a learned car on the lane of its front bumper only: on the
    freeway (seed 22, 324.1, 402.0 and 3,486.4 s) learned cars 1.1–1.5 m off their lane's
    centre towards the next lane were hit by the SUMO car closing there 5–8 m/s faster,
    which never braked; their boxes were 0.3–0.5 m apart sideways, outside the steering
    rule's 0.2-m margin. Learned cars behind see the box and are left to the guard.
    Off by default (``GuardConfig.blind_side_s`` = 0): with it at 3 s the freeway's seed-20
    hour had 56 collisions with driven cars against 1–4 without (seventeenth session,
    ``docs/trace_freeway_3600_s20_blind_s17.json``) — a box over the line violates the
    fence already, and the fence then keeps only its least-violating yaw rates, sharp
    turns: cars swerved 10–18° into their other neighbours. Holding the lateral place
    (no drift further out) rather than forcing it back is the untried next step.
    ``lane_widths``: a dict the caller keeps (lane → width, m)."""
    left, right = fence[0].copy(), fence[1].copy()
    for k, (v, width) in enumerate(zip(vids, widths, strict=True)):
        try:
            lane = sim.vehicle.getLaneID(v)
            if not lane or lane.startswith(":"):
                continue
            if lane not in lane_widths:
                lane_widths[lane] = sim.lane.getWidth(lane)
            half, lat = 0.5 * lane_widths[lane], sim.vehicle.getLateralLanePosition(v)
            to_left, to_right = half - lat - 0.5 * width, half + lat - 0.5 * width
            v_own = speed_of(v)
            if to_left < LINE_NEAR_M and _closing(sim, sim.vehicle.getLeftFollowers(v),
                                                  v_own, learned, speed_of, within_s):
                left[k] = min(left[k], to_left)
            if to_right < LINE_NEAR_M and _closing(sim, sim.vehicle.getRightFollowers(v),
                                                   v_own, learned, speed_of, within_s):
                right[k] = min(right[k], to_right)
        except Exception:  # noqa: BLE001 - no lane known for this one: the fence as it is
            continue
    return (left, right, *fence[2:])


def _closing(sim, followers, v_own: float, learned: set[str], speed_of, within_s: float
             ) -> bool:
    """Whether one of ``followers`` ((id, dist) of SUMO's getNeighbors: the gap to us, m,
    less its minGap) is SUMO-driven and reaches a car at ``v_own`` m/s within
    ``within_s``, or is beside it already at least as fast."""
    for other, dist in followers:
        if other in learned:
            continue
        gap, dv = dist + sim.vehicle.getMinGap(other), speed_of(other) - v_own
        if (gap <= 0.0 and dv >= 0.0) or (dv > 0.0 and gap < dv * within_s):
            return True
    return False
