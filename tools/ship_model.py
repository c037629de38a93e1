"""Ship a trained model as the package default, with its model card.

    python tools/ship_model.py out/default   # the work dir of tools/train_default.sh

Copies ``WORK/run/model.pt`` to ``kigras_sumo/weights/default.pt`` and writes
``kigras_sumo/weights/MODEL_CARD.md`` from the run's and the shards' summaries.
"""

from __future__ import annotations

import json
import shutil
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
WEIGHTS = ROOT / "kigras_sumo" / "weights"


def _shard_rows(summary: dict) -> list[str]:
    rows = []
    for group, t in sorted(summary["totals"].items()):
        rows.append(f"| {group} | {t['sources']} | {t['agents']:,} | {t['steps']:,} | "
                    f"{t['pos_err_mean_m']:.3f} |")
    return rows


def _weights(tc: dict) -> str:
    w = tc.get("site_weights") or {}
    return ", ".join(f"{k} {v:g}" for k, v in sorted(w.items())) or "all 1"


def card(work: Path) -> str:
    run = json.loads((work / "run" / "summary.json").read_text())
    ngsim = json.loads((work / "shards_ngsim" / "summary.json").read_text())
    sumo = json.loads((work / "shards_sumo" / "summary.json").read_text())
    val = run["val"]
    site_rows = [f"| {k.split('/')[1]} | {v:.3f} |" for k, v in sorted(val.items()) if "/" in k]
    tc = run["train_config"]
    return "\n".join([
        "# KiGRAS default model — model card", "",
        f"- Parameters: {run['parameters']:,} (the paper's 0.7 M network: 64-d, 3 fusion + "
        "3 causal temporal layers, 3,969 actions).",
        f"- Trained {run['steps']:,} optimiser steps ({run['epochs']} epoch ends) in "
        f"{run['seconds'] / 60:.0f} min on a 2-core CPU; batch {tc['batch_size']} windows of "
        f"≤ 9 s, AdamW, OneCycle peak lr {tc['lr']}, seed {tc['seed']}.",
        f"- Site weights (repeats per epoch): {_weights(tc)}; {run.get('windows_per_epoch', 0):,}"
        f" windows per epoch out of {run['train_windows']:,} distinct ones.",
        f"- Training samples (2 Hz steps): {run['train_samples']:,}; validation: "
        f"{run['val_samples']:,} (NGSIM held-out maps, see `kigras_sumo/data/split.py`).",
        "", "## Data", "",
        "| shards | sources | agents | 2 Hz steps | label error (m) |", "|---|---|---|---|---|",
        *_shard_rows(ngsim), *_shard_rows(sumo), "",
        "NGSIM: US-101, Lankershim, Peachtree (CommonRoad) and I-80 (SMARTS), real human "
        f"driving, {_smoothing(ngsim)} SUMO: 2 h of SUMO's own drivers (Krauss defaults) "
        "on the five networks of `networks/` — synthetic, and so a different behaviour than "
        "the humans'.",
        "", "## Validation cross-entropy (nats, teacher forcing)", "",
        "| site | CE |", "|---|---|", *site_rows, f"| all | {val['val_ce']:.3f} |", "",
        "For scale: the paper reports 1.786 on WOMD validation with 0.7 M parameters trained "
        "far longer on far more data; a uniform guess over the vocabulary is ln 3969 = 8.29.",
        "", "## Reproduce", "", "```bash", "tools/train_default.sh out/default   "
        "# tokenize NGSIM, record + tokenize 2 h of SUMO, train 75 min",
        "python tools/ship_model.py out/default", "```", "",
        "## Limits", "",
        "- Trained on the CPU within a 90-minute budget: far from converged.",
        "- Closed loop (realism, SUMO, car-following) it is weak: see the measured figures "
        "below and `docs/benchmarks.md`. Treat it as a baseline to improve, not a validated "
        "driver.", ""] + _measured(work))


def _smoothing(summary: dict) -> str:
    sigma = (summary.get("smooth_config") or {}).get("sigma_s", 0.0)
    if not sigma:
        return "labelled from the raw logs (no smoothing)."
    return (f"smoothed (Gaussian σ = {sigma:g} s, `kigras_sumo/smoothing.py`) before "
            "labelling; the label error above is against the smoothed log; rollouts smooth "
            "their 1 s history the same way.")


def _measured(work: Path) -> list[str]:
    """The hand-written 'Measured weaknesses' section kept beside the run, if any."""
    notes = work / "MEASURED.md"
    return [notes.read_text()] if notes.is_file() else []


def main() -> int:
    work = Path(sys.argv[1] if len(sys.argv) > 1 else "out/default")
    WEIGHTS.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(work / "run" / "model.pt", WEIGHTS / "default.pt")
    (WEIGHTS / "MODEL_CARD.md").write_text(card(work))
    print(f"shipped {WEIGHTS / 'default.pt'} "
          f"({(WEIGHTS / 'default.pt').stat().st_size / 1e6:.1f} MB) and MODEL_CARD.md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
