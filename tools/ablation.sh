#!/usr/bin/env bash
# The paper's Table 3 on our data: base, + causal temporal attention, + unified spatial
# representation, + U-embedding — each trained with the same time budget and the recipe's
# data and site weights, once per seed.
# Usage: tools/ablation.sh [WORKDIR] [BUDGET] [SEEDS] [JOBS]
#   WORKDIR must hold shards_ngsim/ and shards_sumo/ (tools/train_default.sh makes them);
#   BUDGET: seconds per run (default 900), or "Nsteps" for N optimiser steps per run —
#   the fairer budget where the machine's speed drifts between runs (a time budget's
#   schedule is fitted to its first steps: on this project's shared CPU the same 1,500 s
#   gave 438 to 586 steps);
#   SEEDS: e.g. "0 1" (default "0"); JOBS: runs side by side (default 1), each on
#   CPUs / JOBS torch threads — every run of a wave then shares the machine alike, and
#   the budget is the same for every rung. A finished run (summary.json) is not rerun.
set -euo pipefail
cd "$(dirname "$0")/.."
work="${1:-out/default}"
budget="${2:-900}"
seeds="${3:-0}"
jobs="${4:-1}"
threads=$(( $(nproc) / jobs > 0 ? $(nproc) / jobs : 1 ))
if [[ "$budget" == *steps ]]; then limit=(--steps "${budget%steps}"); else limit=(--time-budget "$budget"); fi
weights=$(sed -n '/^\[train.site_weights\]/,$p' tools/default_model.toml)
rung() {  # name seed temporal unified u_embedding
    local dir="$work/ablation/$1/seed$2"
    [[ -f "$dir/run/summary.json" ]] && return 0
    mkdir -p "$dir"
    cat > "$dir/config.toml" <<TOML
[model]
temporal = $3
unified = $4
u_embedding = $5

[train]
batch_size = 64
lr = 1.0e-3
epochs = 20
seed = $2
threads = $threads

$weights
TOML
    OMP_NUM_THREADS=$threads kigras-sumo train --data "$work/shards_ngsim" \
        "$work/shards_sumo" --out "$dir/run" --config "$dir/config.toml" \
        "${limit[@]}" > "$dir/train.log" 2>&1
}
runs=()
for seed in $seeds; do
    runs+=("base $seed false false false" "temporal $seed true false false"
           "unified $seed true true false" "u_embedding $seed true true true")
done
for ((i = 0; i < ${#runs[@]}; i += jobs)); do  # waves of JOBS runs
    pids=()
    for ((j = i; j < i + jobs && j < ${#runs[@]}; j++)); do
        # shellcheck disable=SC2086 - the run's fields as arguments
        rung ${runs[j]} &
        pids+=($!)
    done
    for pid in "${pids[@]}"; do wait "$pid"; done  # a failed run stops the ladder
done
python tools/ablation_table.py "$work/ablation"
