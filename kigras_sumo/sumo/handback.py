"""Handing a learned vehicle back to SUMO: its route restored, or the car put back on it."""

from __future__ import annotations

import numpy as np

from kigras_sumo.geometry import centre_to_front, yaw_to_sumo_angle


def restore_route(sim, vid: str, route: tuple[str, ...]) -> None:
    """The demand's ``route`` from where the vehicle is; on an edge off that route
    (moveToXY may map a vehicle anywhere), a new route to the same destination."""
    edge = sim.vehicle.getRoadID(vid)
    if edge in route:
        sim.vehicle.setRoute(vid, list(route[route.index(edge):]))
    elif edge and not edge.startswith(":"):
        sim.vehicle.changeTarget(vid, route[-1])


def put_back(sim, vid: str, state: np.ndarray, route: tuple[str, ...]) -> None:
    """Move a vehicle that left the road onto the nearest place of its route, at its
    speed (a vehicle off every lane would vanish from SUMO on the next step); ``state``:
    its CTRA state (x, y, yaw, v, …), box centre. Where the destination cannot be reached
    from there, the vehicle goes on along SUMO's route."""
    try:
        restore_route(sim, vid, route)
    except Exception:  # noqa: BLE001 - e.g. destination unreachable: keep SUMO's route
        pass
    front = centre_to_front(state[:2], state[2], sim.vehicle.getLength(vid))
    sim.vehicle.moveToXY(vid, "", -1, float(front[0]), float(front[1]),
                         float(yaw_to_sumo_angle(state[2])), keepRoute=1)
    sim.vehicle.setPreviousSpeed(vid, float(max(state[3], 0.0)))
