"""SUMO's drivers see the learned cars that reach into their lane.

SUMO keeps a car moved by ``moveToXY`` on the lane of its front bumper only, with no
shadow lane (eclipse-sumo/sumo#7496, open; ``tests/test_sumo_facts.py``): a learned car
reaching over a lane line is invisible to SUMO's cars in the lane beyond, which drive on
into it. On the freeway (seventeenth session, seed 22) three of the hour's six collisions
with learned cars were of this kind: a learned car 1.1–1.5 m off its lane's centre for
3 s, the SUMO car of the next lane closing 5–8 m/s faster, never braking. SUMO's own
sublane model gives its own cars that reach over a line a shadow, and their followers
in the lane beyond brake.

This module stands in for the shadow lane. At every decision instant, for each learned
car whose box reaches within :data:`SHADOW_MARGIN_M` of a line of its lane (or over
it), every SUMO-driven follower in the lane beyond is held at the speed its own
car-following model keeps behind that car (``getFollowSpeed``), until the next decision
(``slowDown``) — where that binds (no faster than it drives now). Learned followers see the
box in their tokens and are left to the guard.
"""

from __future__ import annotations

from collections.abc import Callable

from kigras_sumo.sumo.world import lane_reach

SHADOW_MARGIN_M = 0.2  # the box within this of a lane line counts as reaching over it (the
# front bumper's lateral place is SUMO's; a car at 2.3° to its lane has its rear corner
# this much further out on a 5-m car)
CAP_SLACK = 0.1  # m/s: a follow speed faster than the follower drives now by more than
# this binds nothing within a step (a few tenths of its acceleration): left alone


def reaching_sides(sim, vids: list[str], widths: list[float], lane_widths: dict
                   ) -> list[tuple[str, int]]:
    """(vehicle, side) for each of ``vids`` (boxes ``widths`` m wide) whose box reaches
    within SHADOW_MARGIN_M of its lane's left (side +1) or right (−1) line, or over it;
    nothing inside a junction or off any lane. ``lane_widths``: a dict the caller keeps
    (lane → width, m)."""
    out = []
    for vid, width in zip(vids, widths, strict=True):
        lane = sim.vehicle.getLaneID(vid)
        if not lane or lane.startswith(":"):
            continue
        reach, side = lane_reach(sim, vid, lane, width, lane_widths)
        if reach > -SHADOW_MARGIN_M:
            out.append((vid, side))
    return out


def follow_caps(sim, sides: list[tuple[str, int]], speed_of: Callable[[str], float],
                learned: set[str], lefthand: bool = False) -> dict[str, float]:
    """Follower → the speed (m/s) it keeps behind the learned cars of ``sides``
    (:func:`reaching_sides`) that reach into its lane, for the SUMO-driven followers
    (not in ``learned``) whose own model would keep them no faster than they drive now
    (within CAP_SLACK);
    ``speed_of``: a learned car's speed (m/s). Followers beside a car (no gap) are left
    to it: braking cannot undo an overlap. ``lefthand``: the network's — SUMO's "left"
    followers are those of the higher-index lane, on the right where traffic keeps left."""
    caps: dict[str, float] = {}
    for vid, side in sides:
        followers = (sim.vehicle.getLeftFollowers(vid) if (side > 0) != lefthand
                     else sim.vehicle.getRightFollowers(vid))
        lead_speed, lead_decel = speed_of(vid), sim.vehicle.getDecel(vid)
        for other, gap in followers:  # gap: bumper to bumper less the follower's minGap
            if other in learned or gap + sim.vehicle.getMinGap(other) <= 0.0:
                continue
            speed = sim.vehicle.getSpeed(other)
            keep = sim.vehicle.getFollowSpeed(other, speed, max(gap, 0.0), lead_speed,
                                              lead_decel, vid)
            if keep < speed + CAP_SLACK:
                caps[other] = min(keep, caps.get(other, keep))
    return caps


def hold_caps(sim, caps: dict[str, float], duration_s: float) -> int:
    """Hold each follower of ``caps`` at its speed for ``duration_s`` (SUMO's ``slowDown``:
    the follower's own speed mode still applies); returns how many were held. A vehicle
    gone meanwhile is skipped."""
    held = 0
    for vid, speed in caps.items():
        try:
            sim.vehicle.slowDown(vid, max(speed, 0.0), duration_s)
            held += 1
        except Exception:  # noqa: BLE001 - it left the simulation: nothing to hold
            continue
    return held
