"""Map-based features: signed distance to the road edge and offroad events.

Road edges run with the road on their left (:func:`kigras_sumo.roadmap.road_edges`), so a
point's signed distance is its distance to the nearest edge segment, negative when it lies
to that segment's left (on the road). A box's distance is that of its most off-road corner.
"""

from __future__ import annotations

import numpy as np

from kigras_sumo.geometry import box_corners
from kigras_sumo.metrics.features import MetricResult
from kigras_sumo.types import MapType, RoadMap


def edge_segments(roadmap: RoadMap) -> np.ndarray:
    """(S, 2, 2) start and end points of every road-edge segment."""
    segs = [np.stack([p[:-1], p[1:]], axis=1) for p in
            (roadmap.polyline(q) for q in range(roadmap.num_polylines)
             if roadmap.kind[q] == MapType.ROAD_EDGE)]
    return np.concatenate(segs) if segs else np.zeros((0, 2, 2))


PIECE_M = 1.0  # segments are cut into pieces this long for the nearest-piece search
CANDIDATES = (8, 64)  # candidate pieces per point, then more for the unsure


def _pieces(segments: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Segments (S, 2, 2) cut into pieces ≤ PIECE_M long, in order: starts, ends (P, 2)."""
    a, ab = segments[:, 0], segments[:, 1] - segments[:, 0]
    n = np.maximum(np.ceil(np.linalg.norm(ab, axis=-1) / PIECE_M), 1).astype(np.int64)
    seg = np.repeat(np.arange(len(n)), n)
    k = np.arange(n.sum()) - np.repeat(np.cumsum(n) - n, n)
    t0, t1 = (k / n[seg])[:, None], ((k + 1) / n[seg])[:, None]
    return a[seg] + t0 * ab[seg], a[seg] + t1 * ab[seg]


def _signed(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distance (N, k) from points p (N, 1, 2) to pieces a–b (N, k, 2), and whether the
    point lies to their left (N, k)."""
    ab = b - a
    t = np.clip(((p - a) * ab).sum(-1) / np.maximum((ab * ab).sum(-1), 1e-12), 0.0, 1.0)
    d = np.linalg.norm(a + t[..., None] * ab - p, axis=-1)
    ap = p - a
    return d, ab[..., 0] * ap[..., 1] - ab[..., 1] * ap[..., 0] > 0


def signed_edge_distance(points: np.ndarray, segments: np.ndarray) -> np.ndarray:
    """Signed distance (N,) of points (N, 2) to the nearest segment (S, 2, 2): > 0 off-road.

    Exact, through a k-d tree of piece midpoints: the k nearest pieces are measured; a
    point whose k-th midpoint is not half a piece beyond its best distance (a piece outside
    the k might be nearer) is measured again with more candidates, at last with all."""
    out = np.full(len(points), np.inf)
    if len(segments) == 0 or len(points) == 0:
        return out
    from scipy.spatial import cKDTree

    a, b = _pieces(segments)
    half = 0.5 * np.linalg.norm(b - a, axis=-1).max()
    tree = cKDTree(0.5 * (a + b))
    todo = np.nonzero(np.isfinite(points).all(1))[0]  # NaN points (not logged) stay inf
    for k in (*CANDIDATES, len(a)):
        k = min(k, len(a))
        dm, j = tree.query(points[todo], k=k)
        dm, j = dm.reshape(len(todo), k), j.reshape(len(todo), k)
        for lo in range(0, len(todo), max(1, 2 ** 20 // k)):  # bounded memory
            sl = slice(lo, lo + max(1, 2 ** 20 // k))
            d, left = _signed(points[todo[sl], None], a[j[sl]], b[j[sl]])
            m = d.argmin(1)
            r = np.arange(len(m))
            out[todo[sl]] = np.where(left[r, m], -d[r, m], d[r, m])
        if k == len(a) or len(todo) == 0:
            break
        todo = todo[dm[:, -1] - half < np.abs(out[todo])]
        if len(todo) == 0:
            break
    return out


def distance_to_road_edge(xy: np.ndarray, yaw: np.ndarray, length: np.ndarray,
                          width: np.ndarray, valid: np.ndarray, segments: np.ndarray
                          ) -> MetricResult:
    """Signed distance (..., A, T) of each box's most off-road corner (m); xy (..., A, T, 2),
    yaw / valid (..., A, T), length / width (A,)."""
    corners = box_corners(xy, yaw, length[:, None], width[:, None])  # (..., A, T, 4, 2)
    d = signed_edge_distance(corners.reshape(-1, 2), segments).reshape(corners.shape[:-1])
    value = d.max(-1)
    ok = valid & np.isfinite(value)
    return MetricResult(np.where(ok, value, np.nan), ok)


def red_light_violations(xy: np.ndarray, valid: np.ndarray, roadmap: RoadMap,
                         signals: np.ndarray) -> np.ndarray:
    """(..., A) bool: the box centre crossed the stop line of a lane whose signal was red
    at the step it crossed. xy (..., A, T, 2), valid (..., A, T), signals (L, T)."""
    from kigras_sumo.types import SignalState

    stops = [q for q in range(roadmap.num_polylines) if roadmap.kind[q] == MapType.STOP_LINE]
    out = np.zeros(valid.shape[:-1], bool)
    p, q = xy[..., :-1, :], xy[..., 1:, :]  # motion segments (..., A, T − 1, 2)
    moved = valid[..., :-1] & valid[..., 1:]
    for k in stops:
        a, b = roadmap.polyline(k)[0], roadmap.polyline(k)[-1]
        red = signals[roadmap.lane[k], :-1] == SignalState.RED  # (T − 1,)
        out |= (_crosses(p, q, a, b) & moved & red).any(-1)
    return out


def _crosses(p: np.ndarray, q: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Whether segments p–q (..., 2) properly cross the segment a–b (2,)."""
    def side(u, v, w):
        return ((v[..., 0] - u[..., 0]) * (w[..., 1] - u[..., 1])
                - (v[..., 1] - u[..., 1]) * (w[..., 0] - u[..., 0]))

    a, b = np.broadcast_to(a, p.shape), np.broadcast_to(b, p.shape)
    return (side(a, b, p) * side(a, b, q) < 0) & (side(p, q, a) * side(p, q, b) < 0)
