"""How much of NGSIM's action labels is noise: label jitter and fit error vs smoothing σ.

    python tools/measure_smoothing.py [--data DIR] [--sigmas 0,0.3,0.5,1] [--out F]

For every recorded CommonRoad window (and the SMARTS I-80 file when present), smooth the
tracks with σ, label them with the inverse kinematics, and report per site: the mean
|change of acceleration| between consecutive 0.5 s labels (human drivers: small), the mean
|acceleration| and |yaw-rate change|, and how far the labels' replay lies from the *raw*
log (mean and p95, m). Prints JSON.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_kinematics import emit, machine  # noqa: E402

from kigras_sumo.actions import ActionVocab  # noqa: E402
from kigras_sumo.data.tokenize import find_sources, read_source  # noqa: E402
from kigras_sumo.inverse import infer_actions  # noqa: E402
from kigras_sumo.smoothing import smooth_tracks  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def _label_stats(raw, sigma: float, vocab: ActionVocab) -> dict[str, np.ndarray]:
    """Per-label arrays of one source's tracks smoothed with σ."""
    lab = infer_actions(smooth_tracks(raw, sigma), vocab)
    tok = lab.tokens
    u = np.where((tok >= 0)[..., None], vocab.decode(np.maximum(tok, 0)), np.nan)
    da = np.abs(np.diff(u[..., 0], axis=1))
    dw = np.abs(np.diff(u[..., 1], axis=1))
    rows = np.nonzero(~lab.skipped)[0]
    steps = lab.t0_index[rows, None] + 5 * np.arange(lab.replay.shape[1])[None]
    steps = np.minimum(steps, raw.num_steps - 1)
    ok = raw.valid[rows[:, None], steps] & np.isfinite(lab.replay[rows, :, 0])
    err = np.linalg.norm(lab.replay[rows, :, :2] - raw.xy[rows[:, None], steps], axis=-1)
    fin = lambda x: x[np.isfinite(x)]  # noqa: E731
    return {"da": fin(da), "dw": fin(dw), "a": fin(np.abs(u[..., 0])), "err": err[ok]}


def measure(files: list[Path], sigmas: list[float]) -> list[dict]:
    vocab, rows = ActionVocab(), []
    scenes = [read_source(f) for f in files]
    for sigma in sigmas:
        per: dict[str, dict[str, list]] = {}
        for scene in scenes:
            got = _label_stats(scene.agents, sigma, vocab)
            site = per.setdefault(scene.site, {k: [] for k in got})
            for k, v in got.items():
                site[k].append(v)
        for site, d in sorted(per.items()):
            c = {k: np.concatenate(v) for k, v in d.items()}
            rows.append({"site": site, "sigma_s": sigma, "labels": int(c["a"].size),
                         "mean_abs_accel_change": float(c["da"].mean()),
                         "mean_abs_accel": float(c["a"].mean()),
                         "mean_abs_yaw_rate_change": float(c["dw"].mean()),
                         "replay_vs_raw_mean_m": float(c["err"].mean()),
                         "replay_vs_raw_p95_m": float(np.percentile(c["err"], 95))})
            print(f"{site:8s} σ {sigma:4.2f}: |Δa| {rows[-1]['mean_abs_accel_change']:.2f} "
                  f"|a| {rows[-1]['mean_abs_accel']:.2f} m/s²  replay vs raw "
                  f"{rows[-1]['replay_vs_raw_mean_m']:.3f} m (p95 "
                  f"{rows[-1]['replay_vs_raw_p95_m']:.3f})", file=sys.stderr)
    return rows


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", type=Path, default=ROOT.parent / "shared" / "data" / "ngsim")
    ap.add_argument("--sigmas", default="0,0.3,0.5,1")
    ap.add_argument("--out", type=Path)
    args = ap.parse_args()
    files = find_sources([args.data / "commonroad" / "recorded"])
    smarts = args.data / "i80_smarts" / "i80_0400-0415_200actors.shf"
    files += [smarts] if smarts.is_file() else []
    if not files:
        print(f"{args.data}: no recorded NGSIM sources", file=sys.stderr)
        return 1
    rows = measure(files, [float(s) for s in args.sigmas.split(",")])
    emit({"measure": "smoothing", "machine": machine(), "files": len(files), "rows": rows},
         args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
