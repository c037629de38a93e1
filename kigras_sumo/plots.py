"""Pictures of an evaluation: rollouts over the map (the paper's Figure 4) and feature
histograms of simulated vs logged values. Matplotlib (Agg), written atomically as PNG."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from kigras_sumo.atomic import atomic_write
from kigras_sumo.types import MapType, Scene

_MAP_STYLE = {MapType.LANE_CENTRE: ("#c8c8c8", 0.6, (0, (4, 4))),
              MapType.LANE_BOUNDARY: ("#9a9a9a", 0.6, "-"),
              MapType.ROAD_EDGE: ("#202020", 1.2, "-"),
              MapType.CROSSWALK: ("#7fb3d5", 0.8, "-"),
              MapType.STOP_LINE: ("#c0392b", 1.2, "-")}


def _figure(**kw):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt, *plt.subplots(**kw)


def _save(plt, fig, path: Path) -> None:
    with atomic_write(path) as f:
        fig.savefig(f, format="png", dpi=130, bbox_inches="tight")
    plt.close(fig)


def plot_rollouts(scene: Scene, states: np.ndarray, driven: np.ndarray, current: int,
                  path: Path, title: str = "") -> None:
    """The map, each driven agent's history (≤ current, black), its R rollouts (R, D, F, 4)
    (one colour per agent, thin) and its logged future (dashed), zoomed to the agents."""
    plt, fig, ax = _figure(figsize=(9, 9))
    tr, rm = scene.agents, scene.roadmap
    xy = states[..., :2]
    lo = np.nanmin(xy.reshape(-1, 2), 0) - 15
    hi = np.nanmax(xy.reshape(-1, 2), 0) + 15
    for q in range(rm.num_polylines):
        p = rm.polyline(q)
        if ((p >= lo) & (p <= hi)).all(1).any():
            color, lw, ls = _MAP_STYLE.get(MapType(rm.kind[q]), ("#cccccc", 0.5, "-"))
            ax.plot(p[:, 0], p[:, 1], color=color, lw=lw, ls=ls, zorder=1)
    colors = plt.get_cmap("tab20")(np.arange(len(driven)) % 20)
    for k, a in enumerate(driven):
        for r in range(xy.shape[0]):
            ax.plot(xy[r, k, :, 0], xy[r, k, :, 1], color=colors[k], lw=0.6, alpha=0.35,
                    zorder=2)
        hist = tr.valid[a, :current + 1]
        ax.plot(tr.xy[a, :current + 1][hist, 0], tr.xy[a, :current + 1][hist, 1], "k-",
                lw=1.6, zorder=3)
        fut = tr.valid[a, current:]
        ax.plot(tr.xy[a, current:][fut, 0], tr.xy[a, current:][fut, 1], color="k", lw=0.9,
                ls="--", zorder=3)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.set_title(title or f"{scene.source}: {states.shape[0]} rollouts of {len(driven)} agents"
                 " (black: 1 s history; dashed: the log)")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    _save(plt, fig, path)


def plot_histograms(samples: dict[str, dict[str, tuple[np.ndarray, np.ndarray]]],
                    ranges: dict[str, tuple[float, float]], path: Path) -> None:
    """Per feature, density histograms of each method's simulated values and of the log.
    ``samples``: method → feature → (simulated, logged) 1-D arrays; ``ranges``: the
    scoring range of each feature (values outside are clipped into it, as when scoring)."""
    feats = list(ranges)
    cols = 4
    rows = -(-len(feats) // cols)
    plt, fig, axes = _figure(nrows=rows, ncols=cols, figsize=(4 * cols, 3.2 * rows))
    axes = np.atleast_1d(axes).ravel()
    for ax, name in zip(axes, feats, strict=False):
        lo, hi = ranges[name]
        bins = np.linspace(lo, hi, 41)
        log = next((v[name][1] for v in samples.values() if name in v), np.zeros(0))
        if len(log):
            ax.hist(np.clip(log, lo, hi), bins, density=True, color="#cccccc", label="log")
        for method, feats_of in samples.items():
            if method != "log" and name in feats_of and len(feats_of[name][0]):
                ax.hist(np.clip(feats_of[name][0], lo, hi), bins, density=True,
                        histtype="step", lw=1.4, label=method)
        ax.set_title(name.replace("_", " "), fontsize=10)
    for ax in axes[len(feats):]:
        ax.axis("off")
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    _save(plt, fig, path)


def plot_gaps(gaps: dict[str, np.ndarray], lengths: list[int], ids: list[str], path: Path,
              dt: float = 0.1) -> None:
    """Bumper gaps over time of a few pairs: one panel per pair, one line per method
    (``gaps``: method → (P, T) m; ``lengths``: valid steps of each pair)."""
    n = len(ids)
    plt, fig, axes = _figure(nrows=1, ncols=n, figsize=(4.2 * n, 3.4), squeeze=False)
    for k, ax in enumerate(axes[0]):
        t = np.arange(lengths[k]) * dt
        for method, g in gaps.items():
            style = dict(color="k", lw=2.0) if method == "log" else dict(lw=1.1)
            ax.plot(t, g[k, :lengths[k]], label=method, **style)
        ax.axhline(0.0, color="#c0392b", lw=0.8)
        ax.set_title(f"pair {ids[k]}", fontsize=10)
        ax.set_xlabel("t (s)")
    axes[0, 0].set_ylabel("gap to the leader (m)")
    axes[0, 0].legend(fontsize=7)
    fig.tight_layout()
    _save(plt, fig, path)


def plot_distributions(hists: dict[str, dict[str, np.ndarray]],
                       bins: dict[str, np.ndarray], path: Path) -> None:
    """Per quantity, each driver's normalised histogram (``hists``: driver → name → counts
    summed over seeds; ``bins``: the edges)."""
    names = list(bins)
    plt, fig, axes = _figure(nrows=1, ncols=len(names), figsize=(4.2 * len(names), 3.3))
    for ax, name in zip(np.atleast_1d(axes), names, strict=True):
        edges = bins[name]
        centre = 0.5 * (edges[1:] + edges[:-1])
        for driver, h in hists.items():
            c = np.asarray(h[name], float)
            if c.sum() > 0:
                ax.step(centre, c / c.sum() / np.diff(edges), where="mid", label=driver)
        ax.set_title(name.replace("_", " "), fontsize=10)
        if name in ("acceleration", "jerk"):
            ax.set_yscale("log")
    np.atleast_1d(axes)[0].legend(fontsize=8)
    fig.tight_layout()
    _save(plt, fig, path)
