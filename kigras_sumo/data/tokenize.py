"""``kigras-sumo tokenize``: sources → training shards, cached, with a summary.

Each source file becomes ``DIR/<split>/<stem>.npz`` (see :mod:`kigras_sumo.data.shards`);
a shard whose cache key (file size, mtime, versions, configs) matches is not rebuilt.
``DIR/summary.json`` lists every source with its agents, 2 Hz steps and label error, and
the totals per split and site.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict
from pathlib import Path

import numpy as np

from kigras_sumo.actions import ActionVocab
from kigras_sumo.atomic import atomic_write
from kigras_sumo.data.commonroad_scene import read_scene
from kigras_sumo.data.files import find_files
from kigras_sumo.data.labels import error_summary
from kigras_sumo.data.scene_io import load_scene
from kigras_sumo.data.shards import read_meta, shard_from_scene, shard_key
from kigras_sumo.data.smarts import read_smarts
from kigras_sumo.data.split import DROP, split_of
from kigras_sumo.errors import DataError
from kigras_sumo.inverse import InverseConfig
from kigras_sumo.parallel import process_pool, shared
from kigras_sumo.smoothing import SmoothConfig, smooth_scene
from kigras_sumo.tokens import TokenConfig
from kigras_sumo.types import Scene


def _tokenize_one(path: Path) -> dict:
    """Build (or reuse) the shard of one source; returns its stats (never raises)."""
    out_dir, inverse, config, smooth = shared()
    split = split_of(path.name)
    if split == DROP:
        return {"source": path.name, "split": DROP}
    out = out_dir / split / f"{path.stem}.npz"
    sigma = smooth.sigma_s if smooth.applies_to(path) else 0.0
    key = shard_key(path, inverse, config, SmoothConfig(sigma))
    meta = read_meta(out) if out.exists() else None
    if meta is not None and meta.get("key") == key:
        return {**meta["stats"], "cached": True}
    try:
        scene, shift = smooth_scene(read_source(path), sigma)
        shard, labels = shard_from_scene(scene, split, ActionVocab(), inverse, config)
    except DataError as e:
        return {"source": path.name, "split": split, "error": str(e)}
    stats = {"source": path.name, "site": scene.site, "split": split,
             "agents": len(shard.seq_agent), "steps": shard.num_samples,
             "skipped_tracks": int(labels.skipped.sum()), **error_summary(labels),
             "smooth_sigma_s": sigma, "smooth_shift_mean_m": shift}
    shard.save(out, key, stats)
    return {**stats, "cached": False}


SOURCE_SUFFIXES = (".xml", ".npz", ".shf")


def read_source(path: Path) -> Scene:
    """A Scene from a CommonRoad ``.xml``, a recorded ``.npz`` or a SMARTS ``.shf``."""
    if path.suffix == ".npz":
        return load_scene(path)
    if path.suffix == ".shf":
        return read_smarts(path)
    return read_scene(path)


def find_sources(paths: Sequence[str | Path]) -> list[Path]:
    """Source files (CommonRoad ``.xml``, recorded ``.npz``, SMARTS ``.shf``) among
    ``paths``, directories searched recursively (``*.net.xml`` maps excluded)."""
    return find_files(paths, SOURCE_SUFFIXES, exclude=(".net.xml",))


def _totals(rows: list[dict]) -> dict:
    out: dict = {}
    for r in rows:
        if "steps" not in r:
            continue
        for group in (f"split:{r['split']}", f"site:{r['site']}"):
            t = out.setdefault(group, {"sources": 0, "agents": 0, "steps": 0, "_err": []})
            t["sources"] += 1
            t["agents"] += r["agents"]
            t["steps"] += r["steps"]
            t["_err"].append((r["pos_err_mean_m"], r["steps"]))
    for t in out.values():
        err = t.pop("_err")
        w = np.array([s for _, s in err], float)
        t["pos_err_mean_m"] = float(np.average([e for e, _ in err], weights=w))
    return out


def tokenize(files: Sequence[Path], out_dir: Path, workers: int = 1,
             inverse: InverseConfig = InverseConfig(), config: TokenConfig = TokenConfig(),
             progress: Callable[[int], None] | None = None,
             smooth: SmoothConfig = SmoothConfig()) -> dict:
    """Tokenize sources (CommonRoad XML, recorded scenes, SMARTS) into ``out_dir``, real
    logs smoothed first (see :mod:`kigras_sumo.smoothing`); returns (and writes) the
    summary."""
    start = time.perf_counter()
    rows = []
    with process_pool(min(workers, len(files)), (out_dir, inverse, config, smooth)) as pool:
        for row in pool.map(_tokenize_one, files):
            rows.append(row)
            if progress is not None:
                progress(1)
    summary = {"sources": rows, "totals": _totals(rows),
               "errors": [r for r in rows if "error" in r],
               "cached": sum(bool(r.get("cached")) for r in rows),
               "seconds": time.perf_counter() - start,
               "inverse_config": asdict(inverse), "token_config": asdict(config),
               "smooth_config": asdict(smooth)}
    with atomic_write(out_dir / "summary.json", "w") as f:
        json.dump(summary, f, indent=2)
        f.write("\n")
    return summary
