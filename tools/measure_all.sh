#!/usr/bin/env bash
# The measurements behind the README, docs/ and the issue notes, after a model is shipped.
# Usage: tools/measure_all.sh [OUT]  (default out/measured). Benchmarks run first, alone;
# then two streams in parallel, one thread each (the machine has 2 cores).
set -uo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/measured}"
mkdir -p "$out"
R=../shared/data/ngsim/commonroad/recorded
python tools/bench_decisions.py --out "$out/bench_decisions.json" > "$out/bench_decisions.log" 2>&1
python tools/bench_cosim.py --out "$out/bench_cosim.json" > "$out/bench_cosim.log" 2>&1
export OMP_NUM_THREADS=1
(
  val=$(python -c "
from pathlib import Path; from kigras_sumo.data.split import split_of
print(' '.join(str(p) for p in sorted(Path('$R').rglob('*_T-1.xml')) if split_of(p.name) == 'val'))")
  kigras-sumo evaluate --scenes $val --rollouts 32 --sumo-rollouts 8 \
      --methods kigras,cv,idm,log,sumo_krauss,sumo_idm,sumo_eidm,sumo_kigras \
      --out "$out/eval_val" > "$out/eval_val.log" 2>&1
  kigras-sumo carfollowing --out "$out/carfollowing" > "$out/carfollowing.log" 2>&1
  kigras-sumo compare intersection --seeds 3 --end 900 --workers 1 \
      --out "$out/compare_intersection" > "$out/compare.log" 2>&1
) &
(
  for s in intersection roundabout arterial grid3x3 freeway; do
    kigras-sumo run "scenarios/$s/$s.sumocfg" --takeover 0.5 --end 3600 --no-fcd --out "$out/run_$s" \
        > "$out/run_$s.log" 2>&1
  done
) &
wait
echo "done: $out"
