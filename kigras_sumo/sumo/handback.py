"""Handing a learned vehicle back to SUMO: its route restored, or the car put back on it."""

from __future__ import annotations

import numpy as np

from kigras_sumo.geometry import centre_to_front, yaw_to_sumo_angle
from kigras_sumo.sumo.world import lane_end, off_network, outside_lane, stuck

LANE_END_REACH_M = 5.0  # standing this close to the end of a lane off its route: waiting


def release_cause(sim, vid: str, lane: str, arrived: bool, width: float,
                  route_step: tuple[str, str] | None, takeover, caches: tuple[dict, dict]
                  ) -> str | None:
    """Why the driven ``vid`` (box ``width`` m) goes back to SUMO now, or None: it left the
    road (``lost_lane``: on no lane and off the network; ``offroad``: its box beyond its
    lane by more than ``takeover.offroad_m``), is on its route's last edge (``arrived``:
    ``route_end``), stood ``stuck_s`` not at a red light (``stuck``: SUMO's junction logic
    takes over), or stood ``lane_end_s`` at the end of a lane that does not lead to the
    route's next edge (``lane_end``: SUMO's lane changing takes over; ``route_step``: the
    route's current and next edge). ``lane``: its lane now (getLaneID); ``takeover``: the
    TakeoverConfig; ``caches``: lane widths and lane → next edges, kept by the caller."""
    if not lane:
        return "lost_lane" if off_network(sim, vid, takeover.offroad_m) else None
    if outside_lane(sim, vid, lane, width, caches[0]) > takeover.offroad_m:
        return "offroad"
    if arrived:
        return "route_end"
    if not (takeover.stuck_s or takeover.lane_end_s):
        return None
    waiting = sim.vehicle.getWaitingTime(vid)  # read once: both rules ask, every step
    if takeover.stuck_s and stuck(sim, vid, takeover.stuck_s, waiting):
        return "stuck"
    if takeover.lane_end_s and waiting >= takeover.lane_end_s \
            and lane_end(sim, vid, route_step, caches[1], lane) < LANE_END_REACH_M:
        return "lane_end"
    return None


def restore_route(sim, vid: str, route: tuple[str, ...]) -> bool:
    """The demand's ``route`` from where the vehicle is; on an edge off that route
    (moveToXY may map a vehicle anywhere), a new route to the same destination. False
    where neither can be done now: on a junction's internal lane that leads elsewhere
    (SUMO refuses any route not through it) — retry once SUMO has moved the vehicle on
    (:func:`retry_routes`)."""
    edge = sim.vehicle.getRoadID(vid)
    if edge in route:
        sim.vehicle.setRoute(vid, list(route[route.index(edge):]))
        return True
    if edge and not edge.startswith(":"):
        sim.vehicle.changeTarget(vid, route[-1])
        return True
    return False


ROUTE_RETRIES = 50  # steps a route that could not be restored is tried again


def retry_routes(sim, pending: dict[str, list], present: set[str]) -> None:
    """Try again to restore the routes of ``pending`` (vehicle → [route, tries left]) of
    vehicles released on a junction's internal lane; drop those restored, gone or out of
    tries. Measured on the freeway: a truck bound for the off-ramp that SUMO mapped onto
    the internal lane towards the main road at the diverge was released with SUMO's
    route to the main road, put back at the end of the off-ramp's lane, and stood there
    for the rest of the hour — the jam behind it stopped 27 learned cars for good."""
    for vid in list(pending):
        route, tries = pending[vid]
        try:
            done = vid not in present or restore_route(sim, vid, route)
        except Exception:  # noqa: BLE001 - e.g. destination unreachable: keep SUMO's route
            done = True
        if done or tries <= 1:
            del pending[vid]
        else:
            pending[vid][1] = tries - 1


def put_back(sim, vid: str, state: np.ndarray, route: tuple[str, ...]) -> bool:
    """Move a vehicle that left the road onto the nearest place of its route, at its
    speed (a vehicle off every lane would vanish from SUMO on the next step); ``state``:
    its CTRA state (x, y, yaw, v, …), box centre. Where the destination cannot be reached
    from there, the vehicle goes on along SUMO's route. Returns :func:`restore_route`'s
    answer (False: retry it after the move)."""
    try:
        restored = restore_route(sim, vid, route)
    except Exception:  # noqa: BLE001 - e.g. destination unreachable: keep SUMO's route
        restored = True
    front = centre_to_front(state[:2], state[2], sim.vehicle.getLength(vid))
    sim.vehicle.moveToXY(vid, "", -1, float(front[0]), float(front[1]),
                         float(yaw_to_sumo_angle(state[2])), keepRoute=1)
    sim.vehicle.setPreviousSpeed(vid, float(max(state[3], 0.0)))
    return restored


def hand_back(sim, vid: str, car, cause: str, reroutes: dict[str, list]) -> None:
    """Give ``vid`` (a :class:`~kigras_sumo.sumo.takeover.Driven`) back to SUMO: its
    demand's route (put back on the road first after ``offroad`` or ``lost_lane``; on a
    junction's internal lane the route goes into ``reroutes``, retried by
    :func:`retry_routes`), its speed and lane-change modes and its speed factor. Never
    raises: a vehicle gone meanwhile needs nothing."""
    try:
        if cause in ("offroad", "lost_lane"):
            restored = put_back(sim, vid, car.state, car.route)
        else:
            restored = restore_route(sim, vid, car.route)
        if not restored:  # on a junction's internal lane: once SUMO has moved it on
            reroutes[vid] = [car.route, ROUTE_RETRIES]
    except Exception:  # noqa: BLE001 - e.g. destination unreachable: keep SUMO's route
        pass
    try:
        sim.vehicle.setSpeedMode(vid, car.speed_mode)
        sim.vehicle.setLaneChangeMode(vid, car.lane_change_mode)
        sim.vehicle.setSpeedFactor(vid, car.speed_factor)
    except Exception:  # noqa: BLE001 - the vehicle may be gone already
        pass
