#!/usr/bin/env bash
# The paper's Table 3 on our data: base, + causal temporal attention, + unified spatial
# representation, + U-embedding — each trained with the same time budget and the recipe's
# data and site weights. Usage: tools/ablation.sh [WORKDIR] [BUDGET_S]
#   WORKDIR must hold shards_ngsim/ and shards_sumo/ (tools/train_default.sh makes them).
set -euo pipefail
cd "$(dirname "$0")/.."
work="${1:-out/default}"
budget="${2:-900}"
weights=$(sed -n '/^\[train.site_weights\]/,$p' tools/default_model.toml)
step() {  # name temporal unified u_embedding
    local dir="$work/ablation/$1"
    mkdir -p "$dir"
    cat > "$dir/config.toml" <<TOML
[model]
temporal = $2
unified = $3
u_embedding = $4

[train]
batch_size = 64
lr = 1.0e-3
epochs = 20
seed = 0

$weights
TOML
    kigras-sumo train --data "$work/shards_ngsim" "$work/shards_sumo" --out "$dir/run" \
        --config "$dir/config.toml" --time-budget "$budget" > "$dir/train.log" 2>&1
}
step base false false false
step temporal true false false
step unified true true false
step u_embedding true true true
python - "$work/ablation" <<'PY'
import json, sys
from pathlib import Path
root = Path(sys.argv[1])
rows = {}
for name in ("base", "temporal", "unified", "u_embedding"):
    s = json.loads((root / name / "run" / "summary.json").read_text())
    rows[name] = {"steps": s["steps"], "seconds": s["seconds"], **s["val"]}
print(json.dumps(rows, indent=2))
(root / "ablation.json").write_text(json.dumps(rows, indent=2) + "\n")
PY
