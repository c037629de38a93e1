"""A SUMO network (.net.xml, read with sumolib) → RoadMap and per-lane signal links.

- lane centres: the shapes of every lane a vehicle may use, junction (internal) lanes
  included; lane index = position in ``lane_ids`` (SUMO lane ids);
- lane boundaries: between neighbouring driving lanes of an edge, the left offset of the
  right one by half its width;
- road edges: the boundary of the union of the lane polygons (centre ± width/2) and the
  junction shapes — sidewalks are not drivable, so curbs become edges — less the caps
  across lanes that start or end at the network's fringe;
- stop lines: across the end of every lane whose connections a traffic light controls;
- crosswalks: the outlines of crossing lanes.

Each lane also gets the (traffic light, link index) that sets its signal: for a normal
lane its straight connection (else its first), for a junction lane its own connection.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import shapely

from kigras_sumo.errors import DataError
from kigras_sumo.roadmap import road_edges
from kigras_sumo.types import MapType, RoadMap, SignalState


@dataclass(frozen=True)
class SumoNetwork:
    """RoadMap of a SUMO network plus where each lane's signal comes from.

    lane_tls: (L,) int32 index into ``tls_ids`` (−1: no signal).  lane_link: (L,) int32
    index into that traffic light's state string.  edge_lanes: edge id → its lane indices.
    via_lanes: (from edge, to edge) → the junction lanes connecting them.
    lane_width: (L,) float64 lane widths (m).  path: the file.  lefthand: traffic keeps
    left (``<net lefthand="true">``): lane 0 is an edge's leftmost lane and SUMO's "left"
    neighbours (``getLeftFollowers``, ``getNeighbors``) are geometrically on the right,
    while lateral places and blinkers stay geometric (``tests/test_lefthand.py``).
    no_foe_logic: the edges that end at a junction without right-of-way logic (types in
    NO_FOE_LOGIC), before which libsumo's ``getJunctionFoes`` crashes
    (:func:`kigras_sumo.sumo.right_of_way.foe_lookahead`).
    """

    roadmap: RoadMap
    lane_tls: np.ndarray
    lane_link: np.ndarray
    tls_ids: tuple[str, ...]
    edge_lanes: dict[str, tuple[int, ...]]
    via_lanes: dict[tuple[str, str], tuple[int, ...]]
    lane_width: np.ndarray
    path: str
    lefthand: bool = False
    no_foe_logic: frozenset[str] = frozenset()


# Junction types with no right-of-way logic: libsumo 1.28's vehicle.getJunctionFoes(v, d)
# segfaults when one lies within d along v's route (measured: tests/test_user_configs.py;
# SUMO's own tools/game/grid6 has them), every other type measured answers.
NO_FOE_LOGIC = ("unregulated", "traffic_light_unregulated")


_SIGNAL_CHARS = {"r": SignalState.RED, "u": SignalState.RED, "y": SignalState.YELLOW,
                 "Y": SignalState.YELLOW, "g": SignalState.GREEN, "G": SignalState.GREEN,
                 "s": SignalState.RED, "o": SignalState.UNKNOWN, "O": SignalState.UNKNOWN}


def lane_signals(net: SumoNetwork, states: dict[str, str]) -> np.ndarray:
    """(L,) int8 SignalState of every lane from ``{tls_id: getRedYellowGreenState()}``."""
    out = np.full(net.lane_tls.shape, SignalState.NONE, np.int8)
    for t, tls in enumerate(net.tls_ids):
        state = states.get(tls)
        rows = np.nonzero(net.lane_tls == t)[0]
        for r in rows:
            link = net.lane_link[r]
            out[r] = (_SIGNAL_CHARS.get(state[link], SignalState.UNKNOWN)
                      if state is not None and link < len(state) else SignalState.UNKNOWN)
    return out


def _drives(lane) -> bool:
    perms = lane.getPermissions()
    return bool(set(perms) - {"pedestrian"}) if perms is not None else True


def _across(lane, at_end: bool) -> np.ndarray:
    """A 2-point line across the lane's start or end (its width, plus 0.2 m)."""
    shape = np.asarray(lane.getShape(), dtype=float)
    p, q = (shape[-1], shape[-2]) if at_end else (shape[0], shape[1])
    d = (p - q) if at_end else (q - p)
    n = np.array([-d[1], d[0]]) / max(np.linalg.norm(d), 1e-9)
    half = 0.5 * lane.getWidth() + 0.1
    return np.array([p + half * n, p - half * n])


def _signal_link(lane) -> tuple[str, int] | None:
    """(tls id, link index) of the lane's straight connection, else its first."""
    conns = [c for c in lane.getOutgoing() if c.getTLSID()]
    if not conns:
        return None
    c = next((c for c in conns if c.getDirection() == "s"), conns[0])
    return c.getTLSID(), c.getTLLinkIndex()


def read_network(path: str | Path) -> SumoNetwork:
    """Read a .net.xml (with junction lanes) into a :class:`SumoNetwork`.

    Raises:
        DataError: the file is missing, not a SUMO network, or has no driving lane.
    """
    import sumolib

    path = Path(path)
    if not path.is_file():
        raise DataError(path, "no such network file")
    try:
        net = sumolib.net.readNet(str(path), withInternal=True)
    except Exception as e:  # sumolib raises SAX and attribute errors on bad input
        raise DataError(path, f"cannot read as a SUMO network: {type(e).__name__}: {e}") from None
    edges = net.getEdges(withInternal=True)
    lanes = [ln for e in edges if e.getFunction() in ("", "internal")
             for ln in e.getLanes() if _drives(ln)]
    if not lanes:
        raise DataError(path, "network has no driving lane")
    return _assemble(net, edges, lanes, path)


class _Polylines:
    """Collects typed polylines for RoadMap.from_polylines."""

    def __init__(self) -> None:
        self.polys: list[np.ndarray] = []
        self.kinds: list[int] = []
        self.lanes: list[int] = []

    def add(self, points, kind: MapType, lane: int = -1) -> None:
        self.polys.append(np.asarray(points, dtype=float)[:, :2])
        self.kinds.append(int(kind))
        self.lanes.append(lane)


def _lane_polygon(lane) -> shapely.Polygon:
    return shapely.buffer(shapely.LineString(lane.getShape()), 0.5 * lane.getWidth(),
                          cap_style="flat")


def _centres_and_edges(net, lanes: list, out: _Polylines) -> None:
    """Lane centres, and road edges around lanes and junctions, without fringe caps."""
    areas, caps = [], []
    for i, ln in enumerate(lanes):
        out.add(ln.getShape(), MapType.LANE_CENTRE, i)
        areas.append(_lane_polygon(ln))
        if ln.getEdge().getFunction() == "":
            if not ln.getIncoming():
                caps.append(_across(ln, at_end=False))
            if not ln.getOutgoing():
                caps.append(_across(ln, at_end=True))
    areas += [shapely.Polygon(n.getShape()) for n in net.getNodes() if len(n.getShape()) >= 3]
    edge_lines, _ = road_edges([a for a in areas if a.is_valid and not a.is_empty], caps)
    for line in edge_lines:
        out.add(line, MapType.ROAD_EDGE)


def _markings(edges: list, out: _Polylines) -> None:
    """Boundaries between neighbouring driving lanes, and crosswalk outlines."""
    for e in edges:
        if e.getFunction() == "":
            drive = [ln for ln in e.getLanes() if _drives(ln)]
            for right in drive[:-1]:  # its left side is the next lane's right side
                off = shapely.offset_curve(shapely.LineString(right.getShape()),
                                           0.5 * right.getWidth())
                if not off.is_empty:
                    out.add(np.asarray(off.coords), MapType.LANE_BOUNDARY)
        elif e.getFunction() == "crossing":
            for ln in e.getLanes():
                out.add(np.asarray(_lane_polygon(ln).exterior.coords), MapType.CROSSWALK)


def _signals(lanes: list, index: dict[str, int], out: _Polylines
             ) -> tuple[list[str], np.ndarray, np.ndarray]:
    """Stop lines, and the (traffic light, link) of every signalled lane."""
    tls_ids: list[str] = []
    lane_tls = np.full(len(lanes), -1, np.int32)
    lane_link = np.full(len(lanes), -1, np.int32)
    for i, ln in enumerate(lanes):
        link = _signal_link(ln) if ln.getEdge().getFunction() == "" else None
        if link is None:
            continue
        out.add(_across(ln, at_end=True), MapType.STOP_LINE, i)
        _set_link(i, link, tls_ids, lane_tls, lane_link)
    for ln in lanes:  # junction lanes take the signal of the connection they belong to
        for c in ln.getOutgoing():
            via = c.getViaLaneID()
            if c.getTLSID() and via in index:
                _set_link(index[via], (c.getTLSID(), c.getTLLinkIndex()), tls_ids, lane_tls,
                          lane_link)
    return tls_ids, lane_tls, lane_link


def _assemble(net, edges: list, lanes: list, path: Path) -> SumoNetwork:
    index = {ln.getID(): i for i, ln in enumerate(lanes)}
    out = _Polylines()
    _centres_and_edges(net, lanes, out)
    _markings(edges, out)
    tls_ids, lane_tls, lane_link = _signals(lanes, index, out)
    roadmap = RoadMap.from_polylines(out.polys, out.kinds, out.lanes, [ln.getID() for ln in lanes])
    return SumoNetwork(roadmap, lane_tls, lane_link, tuple(tls_ids), *_topology(lanes, index),
                       np.array([ln.getWidth() for ln in lanes]), str(path), _lefthand(path),
                       frozenset(e.getID() for e in edges if e.getFunction() == ""
                                 and e.getToNode().getType() in NO_FOE_LOGIC))


def _lefthand(path: Path) -> bool:
    """Whether the network file's ``<net>`` element says ``lefthand="true"`` (the file
    plain or gzipped, ``.net.xml.gz``, as sumolib and SUMO read it)."""
    import xml.etree.ElementTree as ET

    from sumolib.miscutils import openz

    with openz(str(path), "rb") as f:
        for _, element in ET.iterparse(f, events=("start",)):
            if element.tag == "net":
                return element.get("lefthand", "false").lower() in ("true", "1")
    return False


def _topology(lanes: list, index: dict[str, int]) -> tuple[dict, dict]:
    """Lane indices per edge, and the junction lanes of every edge-to-edge connection."""
    edge_lanes: dict[str, list[int]] = {}
    via: dict[tuple[str, str], list[int]] = {}
    by_id = {ln.getID(): ln for ln in lanes}
    for i, ln in enumerate(lanes):
        edge_lanes.setdefault(ln.getEdge().getID(), []).append(i)
        if ln.getEdge().getFunction() != "":
            continue
        for c in ln.getOutgoing():
            key = (c.getFrom().getID(), c.getTo().getID())
            lane_id = c.getViaLaneID()
            while lane_id in index:  # a junction lane may continue in a second one
                via.setdefault(key, []).append(index[lane_id])
                nxt = [o.getViaLaneID() for o in by_id[lane_id].getOutgoing()]
                lane_id = nxt[0] if nxt else ""
    return ({k: tuple(v) for k, v in edge_lanes.items()},
            {k: tuple(sorted(set(v))) for k, v in via.items()})


def _set_link(row: int, link: tuple[str, int], tls_ids: list[str], lane_tls: np.ndarray,
              lane_link: np.ndarray) -> None:
    tls, k = link
    if tls not in tls_ids:
        tls_ids.append(tls)
    lane_tls[row] = tls_ids.index(tls)
    lane_link[row] = k
