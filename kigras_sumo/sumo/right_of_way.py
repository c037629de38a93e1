"""Right of way at junctions: the guard's give-way lines, for SUMO's foes and learned ones.

SUMO's ``getJunctionFoes`` reports the foes SUMO knows to be approaching a junction, and
a vehicle moved by ``moveToXY`` registers no approach: learned foes are invisible to it
until they are inside the junction (measured, 2026-12-13: a learned left-turner on 'g'
turned into an oncoming learned car on 'G' that ``getJunctionFoes`` never listed; the two
then stood locked for two minutes). So among learned vehicles the rule is read from the
links themselves: a vehicle whose next link must yield (lower-case state) stops at the
end of its lane while a learned vehicle on a link with the right of way whose internal
lanes cross its own (``lane.getInternalFoes``) would reach the junction before it has
cleared it (+ ``GIVE_WAY_MARGIN_S``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

STOP_STATES = "rRu"  # SUMO link states a vehicle stops for (red, red-yellow) …
YELLOW_STATES = "yY"  # … and yellow, when it can still stop comfortably
MAJOR = "GMO"  # link states with the right of way (green, major, signal off)
MINOR = "gmsow="  # … and those that must give way; any other state is a stop
GIVE_WAY_MARGIN_S = 1.5  # a foe this much later than our clearing the junction is no foe
FOE_START = 2.0  # m/s: a standing foe counts as one about to go (its light just turned)
CLEAR_SPEED = 3.0  # m/s: the least speed assumed for crossing


@dataclass(frozen=True)
class Approach:
    """A vehicle before a junction: the internal lanes of its connection, their length
    (m), its distance to the junction (m), its speed (m/s) and whether it has the right
    of way."""

    internal: tuple[str, ...]
    length: float
    dist: float
    speed: float
    major: bool


def internal_chain(sim, via: str, cache: dict) -> tuple[tuple[str, ...], float]:
    """The internal lanes from ``via`` on to the next normal lane, and their length (m)."""
    if via not in cache:
        chain, lane = [], via
        while lane.startswith(":") and len(chain) < 4:
            chain.append(lane)
            nxt = sim.lane.getLinks(lane)  # (to lane, …, via internal lane, …) as getNextLinks
            lane = nxt[0][4] if nxt else ""
        cache[via] = (tuple(chain), float(sum(sim.lane.getLength(x) for x in chain)))
    return cache[via]


def approaches(sim, vids: list[str], speed_of: Callable[[str], float], cache: dict
               ) -> dict[str, Approach]:
    """The approach of every vehicle of ``vids`` that is on a normal lane with a link ahead
    that it may use (major or minor); ``speed_of``: a vehicle's speed (m/s) by id."""
    out = {}
    for v in vids:
        lane = sim.vehicle.getLaneID(v)
        links = sim.vehicle.getNextLinks(v) if lane and not lane.startswith(":") else ()
        if not links or links[0][5] not in MAJOR + MINOR or not links[0][4]:
            continue
        chain, length = internal_chain(sim, links[0][4], cache)
        dist = sim.lane.getLength(lane) - sim.vehicle.getLanePosition(v)
        out[v] = Approach(chain, length, max(dist, 0.0), speed_of(v), links[0][5] in MAJOR)
    return out


def must_wait(foe_dist: float, foe_speed: float, clear_dist: float, speed: float) -> bool:
    """Whether a foe ``foe_dist`` m from the junction (or conflict point) at ``foe_speed``
    arrives before the vehicle, ``clear_dist`` m from clearing it at ``speed``, has cleared
    it plus GIVE_WAY_MARGIN_S (standing foes count at FOE_START, slow crossings at
    CLEAR_SPEED)."""
    return (foe_dist / max(foe_speed, FOE_START)
            < clear_dist / max(speed, CLEAR_SPEED) + GIVE_WAY_MARGIN_S)


FOE_LOGIC_MARGIN_M = 1.0  # getJunctionFoes' reach stops this short (m) of a junction
# without right-of-way logic


def foe_lookahead(sim, vid: str, lane: str, lookahead_m: float,
                  no_foe_logic: frozenset[str]) -> float:
    """How far ahead (m) ``getJunctionFoes`` may look for ``vid`` on ``lane``: ``lookahead_m``,
    or short of the first junction on its route without right-of-way logic (the edges
    ending at one: :attr:`SumoNetwork.no_foe_logic`), whose foes libsumo 1.28 segfaults
    looking for (0: not at all). Junction lanes' lengths are not counted: the distance
    read is at most the true one."""
    if not no_foe_logic:
        return lookahead_m
    ahead = sim.lane.getLength(lane) - sim.vehicle.getLanePosition(vid)
    route, at = sim.vehicle.getRoute(vid), sim.vehicle.getRouteIndex(vid)
    for k, edge in enumerate(route[max(at, 0):]):
        if k > 0:
            ahead += sim.lane.getLength(f"{edge}_0")
        if ahead > lookahead_m:
            break
        if edge in no_foe_logic:
            return max(ahead - FOE_LOGIC_MARGIN_M, 0.0)
    return lookahead_m


def sumo_give_way_line(sim, vid: str, speed: float, speed_of: Callable[[str], float],
                       lookahead_m: float = 50.0, no_foe_logic: frozenset[str] = frozenset()
                       ) -> float:
    """Distance (m) to the end of the vehicle's lane where it must wait for a foe SUMO
    knows (getJunctionFoes) with the right of way (inf if none, or once it is inside the
    junction); a foe standing in the conflict area included, one held by its light not
    (the right of way getJunctionFoes reports is the junction's, whatever the lights
    say). ``speed_of``: a vehicle's speed (m/s) by id. ``no_foe_logic``: the network's
    edges before junctions without right-of-way logic, which have no foes to wait for
    (:func:`foe_lookahead`)."""
    lane = sim.vehicle.getLaneID(vid)
    if not lane or lane.startswith(":"):
        return np.inf
    reach = foe_lookahead(sim, vid, lane, lookahead_m, no_foe_logic)
    if reach <= 0.0:
        return np.inf
    for foe, _, foe_dist, ego_exit, _, _, _, ego_yields, _ in sim.vehicle.getJunctionFoes(
            vid, reach):
        if (ego_yields and must_wait(foe_dist, speed_of(foe), ego_exit, speed)
                and not _held(sim, foe)):
            return max(sim.lane.getLength(lane) - sim.vehicle.getLanePosition(vid), 0.0)
    return np.inf


def next_signal(sim, vid: str) -> str:
    """The state of the next signal on ``vid``'s way ('' if none)."""
    tls = sim.vehicle.getNextTLS(vid)
    return tls[0][3] if tls else ""


def _held(sim, vid: str) -> bool:
    return next_signal(sim, vid) in tuple(STOP_STATES)


def learned_give_way(sim, approach: dict[str, Approach], cache: dict) -> dict[str, float]:
    """Distance (m) to the junction for each minor approach that must wait for a major
    one crossing its path; the others are absent."""
    major = [(a, v) for v, a in approach.items() if a.major]
    out = {}
    for v, a in approach.items():
        if a.major or not major:
            continue
        foes = internal_foes(sim, a.internal, cache)
        for b, u in major:
            if (u != v and foes.intersection(b.internal)
                    and must_wait(b.dist, b.speed, a.dist + a.length, a.speed)):
                out[v] = a.dist
                break
    return out


def internal_foes(sim, internal: tuple[str, ...], cache: dict) -> set[str]:
    """The internal lanes crossing or merging with any of ``internal`` (read once)."""
    key = ("foes",) + internal
    if key not in cache:
        cache[key] = set(np.concatenate([sim.lane.getInternalFoes(x) for x in internal]
                                        ).tolist()) if internal else set()
    return cache[key]
