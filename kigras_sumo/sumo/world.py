"""Reading a running SUMO simulation into the project's arrays (libsumo or traci).

``sim`` is the ``libsumo`` or the ``traci`` module — they share one API — so there is one
state-reading function for both. SUMO's conventions are converted here and only here:
positions are front bumpers, angles are degrees clockwise from north.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from types import ModuleType

import numpy as np

from kigras_sumo.data.sumo_network import SumoNetwork, lane_signals
from kigras_sumo.geometry import front_to_centre, sumo_angle_to_yaw
from kigras_sumo.sumo.right_of_way import (
    STOP_STATES,
    YELLOW_STATES,
    next_signal,
    sumo_give_way_line,
)
from kigras_sumo.tokens import WorldState
from kigras_sumo.types import AgentType

_VCLASS_TYPE = {"pedestrian": AgentType.PEDESTRIAN, "bicycle": AgentType.CYCLIST}


@dataclass(frozen=True)
class LiveAgents:
    """All vehicles then all persons now: ids (A,) str, their WorldState and whether each is
    a person (A,) bool."""

    ids: np.ndarray
    world: WorldState
    person: np.ndarray


def _read(domain, ids: list[str], static: dict | None, kind) -> tuple[np.ndarray, ...]:
    """Front-bumper xy (n, 2), SUMO angle (n,), speed, length, width, AgentType of ``ids``;
    the last three are read once per id when a ``static`` cache (id → them) is given."""
    n = len(ids)
    xy = np.array([domain.getPosition(i) for i in ids], dtype=float).reshape(n, 2)
    angle = np.array([domain.getAngle(i) for i in ids], dtype=float)
    speed = np.array([domain.getSpeed(i) for i in ids], dtype=float)
    cache = {} if static is None else static
    for i in ids:
        if i not in cache:
            cache[i] = (domain.getLength(i), domain.getWidth(i), kind(i))
    fixed = np.array([cache[i] for i in ids], dtype=float).reshape(n, 3)
    return xy, angle, speed, fixed[:, 0], fixed[:, 1], fixed[:, 2].astype(np.int8)


def read_agents(sim: ModuleType, static: dict | None = None) -> LiveAgents:
    """Every vehicle and person of the running simulation, as box centres (bulk reads).
    ``static``: a dict kept by the caller so that sizes and types are read once per id."""
    vids, pids = list(sim.vehicle.getIDList()), list(sim.person.getIDList())

    def vehicle_type(v: str) -> int:
        return int(_VCLASS_TYPE.get(sim.vehicle.getVehicleClass(v), AgentType.VEHICLE))

    parts = [_read(sim.vehicle, vids, static, vehicle_type),
             _read(sim.person, pids, None, lambda _: int(AgentType.PEDESTRIAN))]
    xy, angle, speed, length, width, agent_type = (np.concatenate(p)
                                                   for p in zip(*parts, strict=True))
    yaw = sumo_angle_to_yaw(angle)
    centre = front_to_centre(xy, yaw, length)
    world = WorldState(centre, yaw, speed, length, width, agent_type,
                       np.ones(len(vids) + len(pids), bool))
    return LiveAgents(np.array(vids + pids, dtype=str), world,
                      np.array([False] * len(vids) + [True] * len(pids), dtype=bool))


def read_signals(sim: ModuleType, net: SumoNetwork) -> np.ndarray:
    """(L,) int8 SignalState of every lane of ``net`` now."""
    return lane_signals(net, {t: sim.trafficlight.getRedYellowGreenState(t)
                              for t in net.tls_ids})


def route_lanes(sim: ModuleType, net: SumoNetwork, vehicle: str) -> np.ndarray:
    """Lane indices (into ``net.roadmap.lane_ids``) of the vehicle's remaining route: the
    lanes of its route edges from the current one on, and the junction lanes between them."""
    route = list(sim.vehicle.getRoute(vehicle))
    return lanes_of_route(net, route[max(sim.vehicle.getRouteIndex(vehicle), 0):])


def lanes_of_route(net: SumoNetwork, edges: list[str]) -> np.ndarray:
    """Lane indices of route ``edges`` and of the junction lanes between consecutive ones."""
    rows = [r for e in edges for r in net.edge_lanes.get(e, ())]
    for a, b in zip(edges[:-1], edges[1:], strict=True):
        rows.extend(net.via_lanes.get((a, b), ()))
    return np.array(sorted(set(rows)), dtype=np.int64)


def route_mask(sim: ModuleType, net: SumoNetwork, cars: list, lane_row: dict[str, int],
               strategic_m: float = 0.0) -> np.ndarray:
    """(B, L) bool, the lanes of each driven vehicle's remaining route (and the junction
    lanes between), less the wrong lanes near a diverge where ``strategic_m`` > 0
    (:func:`strategic_off`). ``cars``: (vehicle id, its controller state with ``route``,
    ``route_index`` and the ``lanes`` cache, refreshed here once per route edge);
    ``lane_row``: SUMO lane id → row of ``net.roadmap.lane_ids``."""
    on_route = np.zeros((len(cars), len(net.roadmap.lane_ids)), bool)
    for k, (vid, car) in enumerate(cars):
        if car.lanes is None or car.lanes[0] != car.route_index:  # changes per edge only
            car.lanes = (car.route_index,
                         lanes_of_route(net, list(car.route[car.route_index:])))
        on_route[k, car.lanes[1]] = True
        if strategic_m:
            try:
                off = strategic_off(sim, vid, strategic_m)
            except Exception:  # noqa: BLE001 - no best lanes known: the whole route
                off = []
            on_route[k, [lane_row[ln] for ln in off if ln in lane_row]] = False
    return on_route


def strategic_off(sim, vid: str, per_change_m: float) -> list[str]:
    """The lanes of ``vid``'s edge that are off its route now (SUMO lane ids): those more
    than one lane change from a lane that leads on along the route (SUMO's getBestLanes
    offset k, |k| ≥ 2) with less than |k| · ``per_change_m`` m of their continuation
    left — the lanes of a diverge's wrong side close to it, as SUMO's own strategic lane
    changing sees them. The best lanes and their neighbours stay on the route (the NGSIM
    routes are the lanes driven and their neighbours). Why: on the freeway every lane of
    the weave's edge is on the route of cars bound for the off-ramp and the main road
    alike, and the hours broke down at the diverge with learned cars standing at the
    ends of the wrong lanes. Measured with 150 m (eighth session, guard on): seed 0 to
    1,800 s 97.3 % completion (without: 81 % at 1,744 s), but seed 1 jammed by 980 s
    (51 %, 84 collisions per 1,000 km; without: 100 % at 900 s) — the forced changes
    across four lanes of dense traffic collide. Hence off by default
    (``TakeoverConfig.strategic_m``)."""
    pos = sim.vehicle.getLanePosition(vid)
    return [lane for lane, length, _, offset, _, _ in sim.vehicle.getBestLanes(vid)
            if abs(offset) >= 2 and length - pos < abs(offset) * per_change_m]


CURVE_AHEAD_M = 5.0  # the lane's curvature is read over this much of it ahead


def lane_leaders(sim, vids: list[str], world: WorldState, index: dict[str, int],
                 lookahead_m: float = 200.0, decel: float = 4.5,
                 give_way: dict[str, float] | None = None, lefthand: bool = False,
                 no_foe_logic: frozenset[str] = frozenset()) -> tuple[np.ndarray, np.ndarray]:
    """Bumper-to-bumper gap (m) and speed (m/s, from ``world`` at rows ``index``) of each
    vehicle's leader along its lanes — SUMO's getLeader, whose distance excludes the
    follower's minGap —; inf / 0 where there is none within ``lookahead_m``.

    A red signal ahead (getNextTLS) is a stopped leader at its stop line; so is a yellow
    one the vehicle can still stop for at half of ``decel`` (m/s²); so is the end of its
    lane before a junction where it must give way (SUMO's right of way, getJunctionFoes)
    to a foe that would reach their conflict point before the vehicle has cleared it —
    ``give_way``: those distances for learned foes, which getJunctionFoes does not see
    (:mod:`kigras_sumo.sumo.right_of_way`). ``lefthand``, ``no_foe_logic``: the network's
    (:class:`~kigras_sumo.data.sumo_network.SumoNetwork`), for :func:`merging_leader` and
    the give-way line."""
    gap, speed = np.full(len(vids), np.inf), np.zeros(len(vids))
    speed_of = speed_lookup(world, index)
    length_of = lambda vid: (float(world.length[index[vid]]) if vid in index  # noqa: E731
                             else sim.vehicle.getLength(vid))
    learned = set(vids)
    for k, v in enumerate(vids):
        try:
            leader, bumper = _leader(sim, v, lookahead_m, length_of)
            if leader is not None:
                gap[k], speed[k] = max(bumper, 0.0), speed_of(leader)
            v_own = speed_of(v)
            stop = min(_stop_line(sim.vehicle.getNextTLS(v), v_own, decel),
                       sumo_give_way_line(sim, v, v_own, speed_of, no_foe_logic=no_foe_logic),
                       (give_way or {}).get(v, np.inf))
            if stop < gap[k]:
                gap[k], speed[k] = stop, 0.0
            merge, merge_speed = merging_leader(sim, v, learned, speed_of, v_own, lefthand)
            if merge < gap[k]:
                gap[k], speed[k] = merge, merge_speed
        except Exception:  # noqa: BLE001 - no lane leader known for this one
            continue
    return gap, speed


def _leader(sim, vid: str, lookahead_m: float, length_of: Callable[[str], float]
            ) -> tuple[str | None, float]:
    """SUMO's leader of ``vid`` and the gap to it (m, its back to our front), or (None,
    inf). A leader whose centre is behind ours (it overlaps our back) is no leader — the
    guard's rule in the tokens too (:func:`kigras_sumo.guard.leader_ahead`) —, its own
    leader is. Measured on the freeway (seed 0, 2,268 s): a 12 m truck that had changed
    into the lane of a 4.6 m car beside it had that car as SUMO's leader at −11 m, while
    the car's tokens had the truck ahead; each stood for the other for 120 s, until both
    were released ``stuck``, and the queue behind them broke the hour down."""
    got = sim.vehicle.getLeader(vid, lookahead_m)
    if not got or not got[0]:
        return None, np.inf
    first, bumper = got[0], got[1] + sim.vehicle.getMinGap(vid)
    if bumper + 0.5 * (length_of(vid) + length_of(first)) > 0.0:
        return first, bumper
    nxt = sim.vehicle.getLeader(first, lookahead_m)
    if not nxt or not nxt[0] or nxt[0] == vid:
        return None, np.inf
    return nxt[0], bumper + length_of(first) + nxt[1] + sim.vehicle.getMinGap(first)


MERGE_REACH_M = 30.0  # SUMO's drivers changing into a learned car's lane, let in within this
MERGE_DECEL = 3.0  # … if letting it in needs no harder braking than this (m/s²)


def merging_leader(sim, vid: str, learned: set[str], speed_of: Callable[[str], float],
                   v_own: float, lefthand: bool = False) -> tuple[float, float]:
    """Gap (m, bumper to bumper) and speed (m/s) of the nearest SUMO-driven vehicle ahead
    in a lane beside ``vid``'s (at ``v_own`` m/s), at most MERGE_REACH_M ahead, whose
    blinker says it wants into ``vid``'s lane and which ``vid`` can let in braking at most
    MERGE_DECEL — followed as a leader, as SUMO's cooperative drivers do (inf, 0: none).
    Without it, learned cars closed every gap of the freeway's weave: SUMO's cars that
    had to change lanes for their exit reached the lane's end and stood there, and the
    queue behind them never cleared. Without the braking bound, learned cars braked hard
    for cars blinking beside them and SUMO's followers ran into them. ``lefthand``: SUMO's
    higher-index ("left") neighbours are on the right there, and blinkers are geometric."""
    best, best_speed = np.inf, 0.0
    # getNeighbors 0b010: the leaders on the higher-index side, 0b011: on the lower; in a
    # right-hand network those on the left blink right (0b01) to come in, and vice versa
    pairs = ((0b010, 0b10), (0b011, 0b01)) if lefthand else ((0b010, 0b01), (0b011, 0b10))
    for mode, wants in pairs:
        for other, dist in sim.vehicle.getNeighbors(vid, mode):
            if other in learned or not sim.vehicle.getSignals(other) & wants:
                continue
            gap, speed = max(dist + sim.vehicle.getMinGap(vid), 0.0), speed_of(other)
            need = (v_own * v_own - speed * speed) / (2.0 * max(gap, 0.1))  # m/s²
            if gap <= MERGE_REACH_M and gap < best and need <= MERGE_DECEL:
                best, best_speed = gap, speed
    return best, best_speed


def speed_lookup(world: WorldState, index: dict[str, int]) -> Callable[[str], float]:
    """A vehicle's speed (m/s) in ``world`` by id (rows ``index``; 0 for one not in it)."""
    def speed_of(vid: str) -> float:
        j = index.get(vid)
        return float(world.speed[j]) if j is not None else 0.0
    return speed_of


def _stop_line(tls: list, v: float, decel: float) -> float:
    """Distance (m) to the first signal ahead that says stop (inf if none): red, or yellow
    while the vehicle can still stop before it at decel / 2."""
    for _, _, dist, state in tls[:1]:
        if state in STOP_STATES or (state in YELLOW_STATES and dist >= v * v / decel):
            return max(float(dist), 0.0)
    return np.inf


def edge_of(lane: str) -> str:
    """The edge of a lane id, as SUMO's getRoadID says: ``"AB_1"`` → ``"AB"``, a
    junction's internal lane too (``":J0_0_0"`` → ``":J0_0"``)."""
    return lane.rsplit("_", 1)[0]


def lane_end(sim, vid: str, step: tuple[str, str] | None, cache: dict[str, set[str]],
             lane: str | None = None) -> float:
    """Distance (m) from ``vid``'s front bumper to the end of its lane where that lane, of
    the route's current edge ``step[0]``, does not lead to its next edge ``step[1]`` (an
    exit-only lane, a lane that ends); inf where it does, on a junction's internal lane,
    off the route's current edge, on the route's last edge (``step`` None).
    SUMO's own drivers wait there for a gap to change lanes; a learned one that reached
    it at speed had to swerve (measured on the freeway, whose acceleration lane leads
    only to the off-ramp). ``cache``: lane → the edges it leads to, kept by the caller;
    ``lane``: the vehicle's lane if the caller has read it."""
    lane = sim.vehicle.getLaneID(vid) if lane is None else lane
    if step is None or not lane or edge_of(lane) != step[0]:
        return np.inf
    if step[1] in leads_to_edges(sim, lane, cache):
        return np.inf
    return max(sim.lane.getLength(lane) - sim.vehicle.getLanePosition(vid), 0.0)


def leads_to_edges(sim, lane: str, cache: dict[str, set[str]]) -> set[str]:
    """The edges ``lane``'s links lead to (empty where it ends); ``cache``: lane → that
    set, kept by the caller (the network does not change)."""
    if lane not in cache:
        cache[lane] = {edge_of(link[0]) for link in sim.lane.getLinks(lane)}
    return cache[lane]


def stuck(sim, vid: str, after_s: float, waiting_s: float | None = None) -> bool:
    """Whether ``vid`` has stood for ``after_s`` seconds, and not before a red or yellow
    light: a deadlock a learned driver will not leave (two boxes locked at a junction).
    ``waiting_s``: its getWaitingTime if the caller has read it."""
    waiting = sim.vehicle.getWaitingTime(vid) if waiting_s is None else waiting_s
    if waiting < after_s:
        return False
    return next_signal(sim, vid) not in tuple(STOP_STATES + YELLOW_STATES)


def off_network(sim, vid: str, margin_m: float) -> bool:
    """Whether ``vid``'s front bumper lies more than ``margin_m`` beyond the edge of the
    nearest lane. For a vehicle SUMO has mapped to no lane: moveToXY leaves one there also
    on the road, where a lane meets a junction (measured: 0.5 m beside the centre line,
    right at the start of an internal lane of the roundabout)."""
    x, y = sim.vehicle.getPosition(vid)
    edge, pos, index = sim.simulation.convertRoad(x, y)
    px, py = sim.simulation.convert2D(edge, pos, index)
    return float(np.hypot(x - px, y - py)) > 0.5 * sim.lane.getWidth(f"{edge}_{index}") + margin_m


def outside_lane(sim, vid: str, lane: str, width: float, lane_widths: dict[str, float]
                 ) -> float:
    """How far (m) the vehicle's box (``width`` m) reaches beyond the edge of the lane
    SUMO mapped it to (the nearest one: beyond it by more than a lane's width means off
    the road); ``lane_widths``: a cache the caller keeps."""
    return lane_reach(sim, vid, lane, width, lane_widths)[0]


def lane_reach(sim, vid: str, lane: str, width: float, lane_widths: dict[str, float]
               ) -> tuple[float, int]:
    """(how far the box reaches beyond a line of ``lane``, m — negative: inside by that
    much —, which line: +1 left, −1 right), by SUMO's lateral place of its front bumper;
    ``lane_widths``: a cache the caller keeps (lane → width, m)."""
    lateral = sim.vehicle.getLateralLanePosition(vid)  # + left of the lane's centre
    if lane not in lane_widths:
        lane_widths[lane] = sim.lane.getWidth(lane)
    return abs(lateral) + 0.5 * width - 0.5 * lane_widths[lane], 1 if lateral >= 0 else -1


def lateral_room(sim, vid: str, width: float, cache: dict, lefthand: bool = False,
                 lane: str | None = None) -> tuple[float, float, float, float]:
    """Room (m) between the left / right side of ``vid``'s box (``width`` m) and the edges
    of its carriageway — the lanes of its edge that admit its vehicle class —, its
    heading relative to its lane (rad, + left) and the lane's curvature over the next
    CURVE_AHEAD_M (1/m, + left; 0 where the lane ends sooner). (inf, inf, 0, 0) inside a
    junction, on no lane or turned more than 60° from it. ``cache``: a dict the caller
    keeps (per lane: the carriageway's extent left and right of the lane's centre);
    ``lefthand``: the network's (lane 0 is the leftmost there); ``lane``: the vehicle's
    lane if the caller has read it."""
    lane = sim.vehicle.getLaneID(vid) if lane is None else lane
    if not lane or lane.startswith(":"):
        return np.inf, np.inf, 0.0, 0.0
    pos = sim.vehicle.getLanePosition(vid)
    here = sim.lane.getAngle(lane, pos)
    rel = _wrap(math.radians(here - sim.vehicle.getAngle(vid)))  # SUMO: clockwise
    if abs(rel) > np.pi / 3:
        return np.inf, np.inf, 0.0, 0.0
    key = (lane, sim.vehicle.getVehicleClass(vid))
    if key not in cache:
        cache[key] = (*_carriageway(sim, lane, key[1], lefthand), sim.lane.getLength(lane))
    left, right, length = cache[key]
    curvature = 0.0
    if pos + CURVE_AHEAD_M < length:
        ahead = sim.lane.getAngle(lane, pos + CURVE_AHEAD_M)
        curvature = _wrap(math.radians(here - ahead)) / CURVE_AHEAD_M
    lat = sim.vehicle.getLateralLanePosition(vid)  # + left of the lane's centre
    return left - lat - 0.5 * width, right + lat - 0.5 * width, rel, curvature


def line_room(sim, vid: str, width: float, lane: str) -> tuple[float, float]:
    """Room (m) between the left / right side of ``vid``'s box (``width`` m) and the lines
    of its ``lane`` (negative: over one; inf, inf on no lane or a junction's) — lateral
    places are geometric, + left, in left-hand networks too."""
    if not lane or lane.startswith(":"):
        return np.inf, np.inf
    half = 0.5 * sim.lane.getWidth(lane)
    lat = sim.vehicle.getLateralLanePosition(vid)
    return half - lat - 0.5 * width, half + lat - 0.5 * width


def _wrap(angle: float) -> float:
    """One angle (rad) wrapped to [−π, π] (geometry.wrap_angle's scalar twin: 8 µs a call
    less, 17,000 calls per 10 s of the 500-car bench)."""
    return math.remainder(angle, 2.0 * math.pi)


def _carriageway(sim, lane: str, vclass: str, lefthand: bool = False) -> tuple[float, float]:
    """How far the lanes of ``lane``'s edge that admit ``vclass`` and adjoin it reach
    left and right of its centre line (m). Lane indices rise to the left, or to the right
    where traffic keeps left (``lefthand``: measured, a 3-lane road with its fence
    mirrored: 29 collisions in 384 driven km in 5 min, none on its right-hand twin)."""
    edge, index = lane.rsplit("_", 1)
    i = int(index)
    n = sim.edge.getLaneNumber(edge)
    widths = [sim.lane.getWidth(f"{edge}_{k}") for k in range(n)]

    def admits(k: int) -> bool:
        allowed = sim.lane.getAllowed(f"{edge}_{k}")
        return not allowed or vclass in allowed

    lo, hi = i, i
    while lo > 0 and admits(lo - 1):
        lo -= 1
    while hi < n - 1 and admits(hi + 1):
        hi += 1
    half = 0.5 * widths[i]
    higher, lower = half + sum(widths[i + 1:hi + 1]), half + sum(widths[lo:i])
    return (lower, higher) if lefthand else (higher, lower)
