"""``kigras-sumo evaluate``: score methods on logged scenes with the Sim Agents features.

Methods: ``kigras`` (closed-loop rollouts of the model; ``kigras_guard`` with the
safe-speed guard of :mod:`kigras_sumo.guard`), ``cv`` (constant velocity and
heading from the current state), ``idm`` (lane-keeping IDM, see :mod:`kigras_sumo.baselines`),
``log`` (the log scored against itself: the ceiling), and, for NGSIM windows with a SUMO
package, the window driven inside SUMO by ``sumo_krauss`` / ``sumo_idm`` / ``sumo_eidm``
(SUMO's models, default parameters) or ``sumo_kigras`` (the KiGRAS controller), see
:mod:`kigras_sumo.sumo.replay`.
Per method and site, the per-scene scores are averaged; ``DIR/metrics.json`` holds them
all and ``DIR/report.md`` the method × metric table.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, replace
from pathlib import Path

import numpy as np

from kigras_sumo.atomic import atomic_write
from kigras_sumo.baselines import lane_idm
from kigras_sumo.constants import DT_LOG
from kigras_sumo.data.tokenize import read_source
from kigras_sumo.errors import DataError
from kigras_sumo.guard import GuardConfig
from kigras_sumo.kinematics import ctra_rollout
from kigras_sumo.metrics.map_features import edge_segments
from kigras_sumo.metrics.sim_agents import HIST, SceneScores, score_scene
from kigras_sumo.plots import plot_histograms, plot_rollouts
from kigras_sumo.rollout import RolloutConfig, rollout
from kigras_sumo.tokens import StaticMap
from kigras_sumo.types import Scene

METHODS = ("kigras", "kigras_guard", "cv", "idm", "log", "sumo_krauss", "sumo_idm", "sumo_eidm",
           "sumo_kigras")


def _current_states(scene: Scene, driven: np.ndarray, c: int) -> np.ndarray:
    tr = scene.agents
    return np.column_stack([tr.xy[driven, c], tr.yaw[driven, c],
                            np.nan_to_num(tr.speed[driven, c])])


def constant_velocity(scene: Scene, driven: np.ndarray, c: int, r: int) -> np.ndarray:
    """(R, D, F, 4) states of the driven agents holding speed and heading from step c."""
    f = scene.agents.num_steps - c
    s = ctra_rollout(_current_states(scene, driven, c), np.zeros((len(driven), f - 1, 2)),
                     DT_LOG)
    return np.broadcast_to(s, (r,) + s.shape).copy()


def logged(scene: Scene, driven: np.ndarray, c: int, r: int) -> np.ndarray:
    """(R, D, F, 4) the log itself (NaN where not logged) — the ceiling."""
    tr = scene.agents
    s = np.concatenate([tr.xy[driven, c:], tr.yaw[driven, c:, None],
                        np.nan_to_num(tr.speed[driven, c:, None])], -1)
    return np.broadcast_to(s, (r,) + s.shape).copy()


def simulate(scene: Scene, method: str, model, cfg: RolloutConfig, path: Path | None = None,
             sumo_rollouts: int = 8) -> tuple[np.ndarray, np.ndarray]:
    """One method's futures of the scene: states (R, D, F, 4) and the driven agents (D,).
    ``sumo_*`` methods drive the window inside SUMO (its ``_I-1-1`` package beside the
    recording at ``path``) in ``sumo_rollouts`` seeded runs."""
    c = cfg.current
    if method.startswith("sumo_"):
        from kigras_sumo.sumo.replay import package_of
        from kigras_sumo.sumo.replay import sumo_rollouts as drive

        package = package_of(path or scene.source)
        if package is None:
            raise DataError(path or scene.source, "no SUMO package (…_I-1-1) for this window")
        return drive(scene, package, method, c, sumo_rollouts, model)
    if method in ("kigras", "kigras_guard"):
        guard = GuardConfig() if method == "kigras_guard" else None
        res = rollout(model, scene, StaticMap.build(scene.roadmap), replace(cfg, guard=guard))
        return res.states, res.agents
    driven = np.nonzero(scene.agents.valid[:, c])[0]
    make = {"cv": constant_velocity, "idm": lane_idm, "log": logged}[method]
    return make(scene, driven, c, cfg.num_rollouts), driven


def _nanmean(values: list[float]) -> float:
    """Mean of the finite values (NaN when there are none, without a warning)."""
    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    return float(v.mean()) if len(v) else float("nan")


def _mean(rows: list[SceneScores]) -> dict:
    out = {"scenes": len(rows)}
    for k in ("meta", "min_ade", "collision_rate", "offroad_rate", "log_collision_rate",
              "log_offroad_rate"):
        out[k] = _nanmean([getattr(r, k) for r in rows])
    for group in ("features", "buckets"):
        keys = getattr(rows[0], group)
        out[group] = {k: _nanmean([getattr(r, group)[k] for r in rows]) for k in keys}
    return out


def evaluate(paths: Sequence[Path], methods: Sequence[str], model, cfg: RolloutConfig,
             out: Path, progress: Callable[[int], None] | None = None, pictures: int = 3,
             sumo_rollouts: int = 8) -> dict:
    """Score ``methods`` on every scene (with ≥ 1 s of future); writes metrics.json,
    report.md, the rollouts of the first ``pictures`` scenes (of the first method other
    than the log) and the feature histograms."""
    start = time.perf_counter()
    per: dict[str, dict[str, list[SceneScores]]] = {m: {} for m in methods}
    shown = next((m for m in methods if m != "log"), None)
    drawn, timing, failures = 0, {}, []
    for path in paths:
        scene = read_source(path)
        too_short = scene.agents.num_steps <= cfg.current + 10
        if not (too_short or not scene.agents.valid[:, cfg.current].any()):
            seg = edge_segments(scene.roadmap)
            for m in methods:
                t0 = time.perf_counter()
                try:
                    states, driven = simulate(scene, m, model, cfg, path, sumo_rollouts)
                except (RuntimeError, DataError) as e:  # one failed run skips one cell
                    failures.append({"scene": str(path), "method": m, "error": str(e)})
                    continue
                t1 = time.perf_counter()
                scores = score_scene(scene, states, driven, cfg.current, seg)
                timing.setdefault(m, []).append((t1 - t0, time.perf_counter() - t1))
                for site in (scene.site, "all"):
                    per[m].setdefault(site, []).append(scores)
                if m == shown and drawn < pictures:
                    plot_rollouts(scene, states, driven, cfg.current,
                                  out / f"rollouts_{drawn}_{Path(scene.source).stem}.png",
                                  f"{m}: {Path(scene.source).stem}, {cfg.num_rollouts} rollouts"
                                  " (black: 1 s history, dashed: the log)")
                    drawn += 1
        if progress is not None:
            progress(1)
    metrics = {m: {site: _mean(rows) for site, rows in sites.items()} for m, sites in per.items()}
    result = {"metrics": metrics, "rollouts": cfg.num_rollouts, "current": cfg.current,
              "seconds": time.perf_counter() - start,
              "seconds_per_scene": {m: {"simulate": float(np.mean([t[0] for t in v])),
                                        "score": float(np.mean([t[1] for t in v]))}
                                    for m, v in timing.items()},
              "sampling": asdict(replace(cfg.sampling)), "failures": failures}
    out.mkdir(parents=True, exist_ok=True)
    with atomic_write(out / "metrics.json", "w") as f:
        json.dump(result, f, indent=2)
    with atomic_write(out / "report.md", "w") as f:
        f.write(report(metrics, cfg.num_rollouts))
    if any(per.values()):
        plot_histograms(_pooled(per), {k: (v.lo, v.hi) for k, v in HIST.items()},
                        out / "histograms.png")
    return result


def _pooled(per: dict[str, dict[str, list[SceneScores]]]) -> dict:
    """method → feature → (simulated, logged) values pooled over every scene."""
    out = {}
    for m, sites in per.items():
        rows = sites.get("all", [])
        if rows:
            out[m] = {k: tuple(np.concatenate([r.samples[k][i] for r in rows]) for i in (0, 1))
                      for k in rows[0].samples}
    return out


def report(metrics: dict, rollouts: int) -> str:
    """The method × metric table, per site."""
    cols = ["meta", "kinematic", "interactive", "map", "min_ade", "collision_rate",
            "offroad_rate"]
    lines = [f"# Realism ({rollouts} rollouts per agent)\n",
             "| method | site | scenes | " + " | ".join(cols) + " |",
             "|" + "---|" * (len(cols) + 3)]
    for m, sites in metrics.items():
        for site, v in sorted(sites.items()):
            vals = [v["meta"], *(v["buckets"][b] for b in ("kinematic", "interactive", "map")),
                    v["min_ade"], v["collision_rate"], v["offroad_rate"]]
            lines.append(f"| {m} | {site} | {v['scenes']} | "
                         + " | ".join(f"{x:.4f}" for x in vals) + " |")
    return "\n".join(lines) + "\n"
