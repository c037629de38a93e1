"""The ablation ladder's table: validation CE per NGSIM site of every rung and seed.

Usage: ``python tools/ablation_table.py WORK/ablation`` — reads
``WORK/ablation/<rung>/seed<N>/run/summary.json`` (tools/ablation.sh), writes
``WORK/ablation/ablation.json`` (per seed, and the mean over seeds) and prints the markdown
table of the README: each rung's mean over seeds, with the range of the seeds where
there are several, and the paper's WOMD figure beside.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

RUNGS = (("base", "base", 1.966), ("temporal", "+ causal temporal attention", 1.879),
         ("unified", "+ unified spatial representation", 1.839),
         ("u_embedding", "+ U-embedding (the full model)", 1.786))
COLUMNS = (("val_ce/Lanker", "Lankershim"), ("val_ce/Peach", "Peachtree"),
           ("val_ce/US101", "US-101"), ("val_ce", "all"))


def collect(root: Path) -> dict:
    """{rung: {"seeds": {seed: {steps, seconds, val_ce…}}, "mean": {…}}} of the runs found."""
    out = {}
    for name, _, _ in RUNGS:
        seeds = {}
        for summary in sorted((root / name).glob("seed*/run/summary.json")):
            s = json.loads(summary.read_text())
            seeds[summary.parent.parent.name.removeprefix("seed")] = {
                "steps": s["steps"], "seconds": round(s["seconds"], 1), **s["val"]}
        if seeds:
            keys = [k for k in next(iter(seeds.values())) if k.startswith("val_ce")]
            mean = {k: sum(r[k] for r in seeds.values()) / len(seeds) for k in keys}
            out[name] = {"seeds": seeds, "mean": mean}
    return out


def cell(rows: dict, key: str) -> str:
    values = [r[key] for r in rows["seeds"].values()]
    mean = rows["mean"][key]
    if len(values) == 1:
        return f"{mean:.3f}"
    return f"{mean:.3f} ({min(values):.3f}–{max(values):.3f})"


def table(rows: dict) -> str:
    head = ["model", "seeds", "steps"] + [c for _, c in COLUMNS] + ["paper (WOMD)"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for name, label, paper in RUNGS:
        if name not in rows:
            continue
        r = rows[name]
        steps = "/".join(str(s["steps"]) for s in r["seeds"].values())
        lines.append("| " + " | ".join([label, str(len(r["seeds"])), steps]
                                       + [cell(r, k) for k, _ in COLUMNS] + [f"{paper:.3f}"])
                     + " |")
    return "\n".join(lines)


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    root = Path(argv[0])
    rows = collect(root)
    if not rows:
        print(f"error: {root}: no <rung>/seed<N>/run/summary.json found", file=sys.stderr)
        return 1
    tmp = root / "ablation.json.tmp"
    tmp.write_text(json.dumps(rows, indent=2) + "\n")
    tmp.replace(root / "ablation.json")
    print(table(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
