"""Junction crossings by SUMO: where a learned car hands over before a conflict, and back.

A vehicle moved by ``moveToXY`` registers no approach at a junction, so SUMO's drivers do
not yield to it and its own right of way must be guessed (:mod:`right_of_way`); measured
(2026-12-13, ``docs/benchmarks.md``): learned left-turners on permissive links stood at
give-way lines, boxes locked inside junctions, pedestrians walked into learned cars
standing on crosswalks, 10–79 % of learned trips completed. With ``junctions="sumo"``
(``TakeoverConfig``) a learned car is handed to SUMO's junction model shortly before
every junction link that has foes or turns tighter than a learned car can (SHARP_RADIUS_M),
and as soon as it is on a lane that does not lead on
along its route (the model knows the route by edges, not by lanes: SUMO's strategic lane
changing takes it to a lane that does), and taken over again once it has ``history_s`` of
SUMO-driven history, the next conflict is far enough ahead, it has left the edge it was
handed over on for a conflict, and SUMO has it settled on its lane (:func:`may_take_over`).

A *fork* — the end of a route edge where some lanes do not lead to the route's next edge,
like the freeway's diverge at C — is a conflict too, ``fork_m`` before it: there the cars
bound elsewhere change lanes across the car's own, and SUMO's cooperative lane changing
makes room for them where the learned drivers, who see no blinkers, did not (measured:
every freeway-hour breakdown traced in the seventh and eighth sessions began within 50 m
of the diverge; ``docs/benchmarks.md``, ninth session).
"""

from __future__ import annotations

import math

import numpy as np

from kigras_sumo.lane_fence import FENCE_MARGIN_M
from kigras_sumo.sumo.right_of_way import internal_chain, internal_foes
from kigras_sumo.sumo.world import edge_of, lane_end, leads_to_edges, outside_lane

HANDOFF_M = 15.0  # hand over this far before a conflict …
HANDOFF_S = 3.0  # … plus this many seconds of driving at the current speed
RETAKE_MARGIN_M = 10.0  # take over again only this much farther from the next conflict
RETAKE_LATERAL_M = 0.3  # … and SUMO's car at most this far (m) off its lane's centre, its
# box's sides at least the lane fence's margin inside the lane's edges (:func:`centred`) …
RETAKE_HEADING_DEG = 3.0  # … turned at most this much from its lane
FORK_M = 100.0  # a fork counts as a conflict this far before the end of its edge
SHARP_RADIUS_M = 4.5  # a junction link turning tighter than this (m) is SUMO's too: the
# guard allows no yaw rate above speed / 4.5 m (GuardConfig.min_turn_radius_m), so a
# learned car cannot follow it (a random netgenerate network's 90° bend in 2.6 m: the car
# left the road; thirtieth session)
JUNCTION_MODES = ("sumo", "kigras")


def handoff_distance(speed: float) -> float:
    """How far (m) before a conflict a car at ``speed`` (m/s) is handed to SUMO."""
    return HANDOFF_M + HANDOFF_S * max(speed, 0.0)


def conflict_ahead(sim, vid: str, route_step: tuple[str, str] | None, caches: dict,
                   lane: str | None = None, fork_m: float = FORK_M) -> float:
    """Distance (m) from ``vid``'s front bumper to the next place SUMO's rules should
    handle: its next stop (:func:`stop_ahead`), the end of its lane before a junction link
    whose internal lanes have foes or turn tighter than SHARP_RADIUS_M (:func:`_too_sharp`), or
    ``fork_m`` before the end of a fork (:func:`_is_fork`; ``fork_m`` 0: forks are not
    handed over). 0 on a junction's internal lane and on a lane that does not lead to the
    route's next edge (``route_step``: the route's current and next edge;
    :func:`world.lane_end`); inf where none lies ahead on this lane. ``caches``: a dict
    kept by the caller (links and their foes, lane → next edges, what ends each lane on
    each route step); ``lane``: the vehicle's lane if the caller has read it."""
    lane = sim.vehicle.getLaneID(vid) if lane is None else lane
    if not lane:
        return np.inf
    if lane.startswith(":"):
        return 0.0
    dist = _lane_conflict(sim, vid, route_step, caches, lane, fork_m)
    return min(dist, stop_ahead(sim, vid)) if dist > 0.0 else dist


def stop_ahead(sim, vid: str) -> float:
    """Distance (m) along its route from ``vid``'s front bumper to its next stop's end (a
    ``<stop>`` of its route: a bus stop, parking, a halt; inf without one, or one it cannot
    reach on its route). A moved car ran past its stop and SUMO marked it stopped there,
    reading speed 0 while ``moveToXY`` went on moving it: SUMO stops it instead."""
    stops = sim.vehicle.getStops(vid, 1)  # 0.7 µs without a stop
    if not stops:
        return np.inf
    lane = stops[0].lane
    d = sim.vehicle.getDrivingDistance(vid, edge_of(lane), stops[0].endPos,
                                       int(lane.rsplit("_", 1)[1]))
    return d if d >= 0.0 else np.inf  # (unreachable: SUMO's INVALID_DOUBLE_VALUE)


def _lane_conflict(sim, vid: str, route_step: tuple[str, str] | None, caches: dict,
                   lane: str, fork_m: float) -> float:
    """:func:`conflict_ahead`'s distance (m) on a normal ``lane``, stops aside."""
    ends = caches.setdefault("ends", {})  # (lane, route step) → (what ends it, its length)
    key = (lane, route_step)
    if key not in ends:
        ends[key] = (_lane_end_kind(sim, vid, lane, route_step, caches),
                     sim.lane.getLength(lane))
    kind, length = ends[key]
    if kind == "wrong_lane":  # measured on the freeway: learned cars stayed in the lanes
        return 0.0  # they came in and stood at the weave's lane ends
    if kind == "conflict":
        return max(length - sim.vehicle.getLanePosition(vid), 0.0)
    if kind == "fork" and fork_m > 0:
        return max(length - sim.vehicle.getLanePosition(vid) - fork_m, 0.0)
    return np.inf


def _lane_end_kind(sim, vid: str, lane: str, route_step: tuple[str, str] | None,
                   caches: dict) -> str | None:
    """What ends ``lane`` for ``vid`` on ``route_step``: "wrong_lane" (it does not lead to
    the route's next edge), "conflict" (a junction link with foes, or too sharp a one),
    "fork" (a lane of its
    edge does not lead on), or None."""
    leads_to = caches.setdefault("leads_to", {})
    if np.isfinite(lane_end(sim, vid, route_step, leads_to, lane)):
        return "wrong_lane"
    links = sim.vehicle.getNextLinks(vid)
    if links and links[0][4] and (_has_foes(sim, links[0][4], caches)
                                  or _too_sharp(sim, lane, links[0][4], caches)):
        return "conflict"
    if route_step is not None and _is_fork(sim, lane, route_step, leads_to):
        return "fork"
    return None


def _is_fork(sim, lane: str, route_step: tuple[str, str], leads_to: dict) -> bool:
    """Whether ``lane``, on the route's current edge ``route_step[0]``, ends where the
    edge's lanes part: some lane of that edge does not lead to the next edge
    ``route_step[1]`` (it leads elsewhere, or ends). ``leads_to``: lane → the edges it
    leads to (:func:`world.leads_to_edges`), kept by the caller."""
    edge = edge_of(lane)
    if edge != route_step[0]:
        return False
    lanes = (f"{edge}_{i}" for i in range(sim.edge.getLaneNumber(edge)))
    return any(route_step[1] not in leads_to_edges(sim, other, leads_to) for other in lanes)


def route_step_of(sim, vid: str) -> tuple[str, str] | None:
    """A SUMO-driven vehicle's current route edge and the next (None on the last)."""
    route, i = sim.vehicle.getRoute(vid), max(sim.vehicle.getRouteIndex(vid), 0)
    return (route[i], route[i + 1]) if i + 1 < len(route) else None


def may_take_over(sim, vid: str, speed: float, caches: dict, fork_m: float = FORK_M,
                  history_s: float = 0.0, handed_on: str | None = None) -> bool:
    """Whether a SUMO-driven ``vid`` at ``speed`` (m/s) may be taken over: not inside a
    junction, RETAKE_MARGIN_M beyond the handoff distance from the next conflict
    (``fork_m`` as :func:`conflict_ahead`'s), no longer on ``handed_on`` (the edge it was
    handed over on for a conflict: :func:`handed_on`), :func:`centred` on its lane, and
    its last ``history_s`` of driving on its lane (front bumper ≥
    speed · history_s along it): behind a junction, not while it still turns out of it.

    The history's last interval fills the model's U-embedding, and a car taken over at the
    junction's exit went on turning (measured on the arterial: 7 of 8 collisions of an
    hour in the first 10 m behind a junction, two cars that had turned in from both sides
    side by side, one of them drifting on across the lane line; ``docs/benchmarks.md``,
    ninth session). The handoff edge and the lateral place: the handoff distance shrinks
    with the speed, and a car SUMO slowed in the queue before the junction was taken back
    35 m before it, where SUMO had moved it to the carriageway's edge for its turn; and one
    SUMO had moved into the next lane was taken back as its centre crossed the lane line,
    1–1.5 m off its new lane's centre, and the model kept it there, straddling the line in
    queues (traced, arterial, ``--ahead``, twenty-eighth session)."""
    lane, pos = sim.vehicle.getLaneID(vid), sim.vehicle.getLanePosition(vid)
    if not lane or pos < speed * history_s or edge_of(lane) == handed_on:
        return False  # (no lane: teleporting)
    dist = conflict_ahead(sim, vid, route_step_of(sim, vid), caches, lane, fork_m)
    return (dist > handoff_distance(speed) + RETAKE_MARGIN_M
            and centred(sim, vid, caches, lane, pos))


def centred(sim, vid: str, caches: dict, lane: str | None = None, pos: float | None = None
            ) -> bool:
    """Whether SUMO has ``vid`` settled on its lane: within RETAKE_LATERAL_M of its centre,
    its box's sides FENCE_MARGIN_M or more inside the lane's edges (a box wider than that:
    on the centre), and turned at most RETAKE_HEADING_DEG from the lane where its middle is
    (a car's SUMO angle runs from its back to its front: on a bend, the lane's direction
    there). Traced (twenty-eighth session): at the intersection a van 2.5 m wide taken over
    0.25 m off the centre of a 3.2-m lane had 0.10 m to the carriageway's edge, and the
    fence left only hard turns away from it, into the next lane and the car there; on the
    arterial a car taken over 5 m behind a junction, still turned 15° from its lane from
    the turn, held that heading into the next lane, in front of a SUMO car. ``caches``: the
    caller's, lane widths kept in it; ``lane``, ``pos``: its lane and place on it if read."""
    lane = sim.vehicle.getLaneID(vid) if lane is None else lane
    pos = sim.vehicle.getLanePosition(vid) if pos is None else pos
    width = sim.vehicle.getWidth(vid)
    widths = caches.setdefault("lane_width", {})
    reach = outside_lane(sim, vid, lane, width, widths)  # (< 0: inside its lane's lines)
    off = reach + 0.5 * (widths[lane] - width)  # |lateral place|
    if off > RETAKE_LATERAL_M + 1e-6 or (reach > -FENCE_MARGIN_M + 1e-6 and off > 1e-6):
        return False
    middle = max(pos - 0.5 * sim.vehicle.getLength(vid), 0.0)
    turned = math.remainder(sim.vehicle.getAngle(vid) - sim.lane.getAngle(lane, middle), 360.0)
    return abs(turned) <= RETAKE_HEADING_DEG


def handed_on(caches: dict, lane: str, route_step: tuple[str, str] | None) -> str | None:
    """The edge of ``lane`` where a car is handed over on it for a conflict or a fork ahead
    (:func:`conflict_ahead` with these ``caches`` has read what ends it): it is not taken
    back on that edge. None where the lane does not lead on along the route: SUMO changes
    it to one that does, and the model may take it back there."""
    kind = caches.get("ends", {}).get((lane, route_step), (None,))[0]
    return None if kind == "wrong_lane" else edge_of(lane)


def _has_foes(sim, via: str, caches: dict) -> bool:
    """Whether the junction connection entered by internal lane ``via`` crosses or merges
    with any other (``lane.getInternalFoes`` of its internal lanes; read once)."""
    links = caches.setdefault("links", {})
    chain, _ = internal_chain(sim, via, links)
    return bool(internal_foes(sim, chain, links))


def _too_sharp(sim, lane: str, via: str, caches: dict) -> bool:
    """Whether the junction link from ``lane`` entered by internal lane ``via`` turns
    tighter than SHARP_RADIUS_M (:func:`turn_radius` of the path from ``lane``'s last
    segment over the internal lanes to the next normal lane's first)."""
    chain, length = internal_chain(sim, via, caches.setdefault("links", {}))
    nxt = sim.lane.getLinks(chain[-1]) if chain else ()
    xy = [*sim.lane.getShape(lane)[-2:]]
    for internal in chain:
        xy += sim.lane.getShape(internal)
    if nxt:
        xy += sim.lane.getShape(nxt[0][0])[:2]
    return turn_radius(np.asarray(xy, float), length) < SHARP_RADIUS_M


def turn_radius(xy: np.ndarray, length: float) -> float:
    """The mean radius (m) of a path turning along polyline ``xy`` (N, 2) m within
    ``length`` m: ``length`` over the sum of its absolute heading changes (inf for a
    straight one, or for less than 10° in all)."""
    d = np.diff(xy, axis=0)
    d = d[np.hypot(d[:, 0], d[:, 1]) > 1e-6]
    heading = np.arctan2(d[:, 1], d[:, 0])
    turn = float(np.abs(np.angle(np.exp(1j * np.diff(heading)))).sum())
    return length / turn if turn > math.radians(10.0) else math.inf
