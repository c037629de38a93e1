"""Non-learned references for closed-loop evaluation on logged scenes.

- constant velocity: speed and heading held from the current state;
- lane-keeping IDM: each agent follows the lane centre it is on (the nearest one heading
  within 45° of it; straight on past its end), its speed set by the Intelligent Driver
  Model against the nearest agent ahead on that path (simulated agents see each other:
  the baseline is reactive). Desired speed = the agent's highest logged speed in the
  history, at least 5 m/s. It starts where the agent is and joins its lane centre over
  BLEND_S (a jump onto the lane would be a speed spike); braking is bounded by B_MAX.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kigras_sumo.constants import DT_LOG
from kigras_sumo.geometry import wrap_angle
from kigras_sumo.roadmap import densify
from kigras_sumo.types import MapType, Scene

BLEND_S = 2.0  # s to join the lane centre from the current position
B_MAX = 9.0  # m/s², the hardest braking (IDM alone is unbounded when the gap closes)


@dataclass(frozen=True)
class IDMParams:
    """IDM: a_max (m/s²), comfortable b (m/s²), headway T (s), jam gap s0 (m), δ."""

    a_max: float = 1.5
    b: float = 2.0
    headway: float = 1.2
    s0: float = 2.0
    delta: float = 4.0


def idm_accel(v: np.ndarray, v0: np.ndarray, gap: np.ndarray, dv: np.ndarray,
              p: IDMParams = IDMParams()) -> np.ndarray:
    """IDM acceleration (...) for speed v, desired speed v0, gap to the leader (inf: none)
    and approach rate dv = v − v_leader (all (...), SI)."""
    s_star = p.s0 + np.maximum(0.0, v * p.headway + v * dv / (2 * np.sqrt(p.a_max * p.b)))
    free = 1.0 - (v / np.maximum(v0, 0.1)) ** p.delta
    return p.a_max * (free - (s_star / np.maximum(gap, 0.1)) ** 2)


def _paths(scene: Scene, xy: np.ndarray, yaw: np.ndarray, length: float
           ) -> tuple[np.ndarray, np.ndarray]:
    """For each agent (D,), points (D, N, 2) every 0.5 m along its lane from its nearest
    point (straight on past the lane's end) and their headings (D, N)."""
    rm = scene.roadmap
    lanes = [densify(rm.polyline(q), 0.5) for q in range(rm.num_polylines)
             if rm.kind[q] == MapType.LANE_CENTRE]
    n = int(length / 0.5) + 1
    pts, hdg = np.zeros((len(xy), n, 2)), np.zeros((len(xy), n))
    for i in range(len(xy)):
        best, start, lane = np.inf, 0, None
        for ln in lanes:
            d = np.linalg.norm(ln - xy[i], axis=1)
            seg = np.diff(ln, axis=0)
            head = np.arctan2(seg[:, 1], seg[:, 0])
            ok = np.abs(wrap_angle(head - yaw[i])) < np.pi / 4
            d = np.where(np.append(ok, ok[-1:]), d, np.inf)
            k = int(np.argmin(d))
            if d[k] < best:
                best, start, lane = d[k], k, ln
        if lane is None or best > 5.0:  # off every lane: straight ahead
            lane, start = xy[i][None] + np.zeros((1, 2)), 0
        path = lane[start:]
        direction = (path[-1] - path[-2]) if len(path) > 1 else np.array([np.cos(yaw[i]),
                                                                           np.sin(yaw[i])])
        direction = direction / max(np.linalg.norm(direction), 1e-9)
        extra = path[-1] + 0.5 * np.arange(1, n + 1)[:, None] * direction
        full = np.concatenate([path, extra])[:n]
        pts[i] = full
        step = np.diff(full, axis=0, append=full[-1:] + direction * 0.5)
        hdg[i] = np.arctan2(step[:, 1], step[:, 0])
    return pts, hdg


def lane_idm(scene: Scene, driven: np.ndarray, c: int, r: int,
             params: IDMParams = IDMParams()) -> np.ndarray:
    """(R, D, F, 4) states of the driven agents under lane-keeping IDM from step c."""
    tr = scene.agents
    f = tr.num_steps - c
    v = np.nan_to_num(tr.speed[driven, c])
    v0 = np.maximum(np.nanmax(np.where(tr.valid[driven, :c + 1], tr.speed[driven, :c + 1],
                                       np.nan), axis=1), 5.0)
    pts, hdg = _paths(scene, tr.xy[driven, c], tr.yaw[driven, c], 40.0 * f * DT_LOG + 10)
    s = np.zeros(len(driven))
    out = np.zeros((len(driven), f, 4))
    offset = tr.xy[driven, c] - pts[:, 0]  # (D, 2) from the lane centre, blended away
    for t in range(f):
        k = np.minimum((s / 0.5).astype(int), pts.shape[1] - 1)
        w = 0.5 * (1 + np.cos(np.pi * min(t * DT_LOG / BLEND_S, 1.0)))  # 1 → 0, smooth
        xy = pts[np.arange(len(driven)), k] + w * offset
        yaw = hdg[np.arange(len(driven)), k]
        out[:, t] = np.column_stack([xy, yaw, v])
        if t == f - 1:
            break
        gap, dv = _leaders(scene, c + t, driven, xy, yaw, v)
        a = np.maximum(idm_accel(v, v0, gap, dv, params), -B_MAX)
        v_new = np.maximum(v + a * DT_LOG, 0.0)
        s = s + 0.5 * (v + v_new) * DT_LOG
        v = v_new
    return np.broadcast_to(out, (r,) + out.shape).copy()


def _leaders(scene: Scene, t: int, driven: np.ndarray, xy: np.ndarray, yaw: np.ndarray,
             v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Bumper gap (D,) to the nearest agent ahead within 1.8 m of the heading line (the
    driven ones at their simulated states, the rest as logged) and the approach rate."""
    tr = scene.agents
    oxy = np.where(tr.valid[:, t, None], tr.xy[:, t], np.nan)
    oyaw, ov = tr.yaw[:, t], np.nan_to_num(tr.speed[:, t])
    oxy[driven], oyaw[driven], ov[driven] = xy, yaw, v
    d = oxy[None] - xy[:, None]  # (D, A, 2)
    c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
    lon, lat = c * d[..., 0] + s * d[..., 1], c * d[..., 1] - s * d[..., 0]
    ahead = (lon > 0) & (np.abs(lat) < 1.8) & np.isfinite(lon)
    ahead[np.arange(len(driven)), driven] = False
    half = 0.5 * (tr.length[driven, None] + tr.length[None])
    gap = np.where(ahead, lon - half, np.inf)
    j = gap.argmin(1)
    g = gap[np.arange(len(driven)), j]
    dv = v - ov[j] * np.cos(wrap_angle(oyaw[j] - yaw))
    return g, np.where(np.isfinite(g), dv, 0.0)
