#!/usr/bin/env bash
# The thesis's chapter-7 experiment at a reduced scale: `studio experiment` on each
# mission preset, then its scores per method (median and notch: `studio summary`), the notched
# box plots and the t-plot. The experiments are resumable: run the same command again to go on
# with the missions not finished (DIR keeps them).
# Usage: experiment_protocol.sh STUDIO DIR [--designs K] [--iterations N] [--budget B]
#                               [--evaluation-runs R] [--seed S] [--missions "aac homing sac cfa"]
set -euo pipefail
studio=$1
dir=$2
shift 2
designs=5 iterations=10 budget=2000 evaluation=10 seed=1 missions="aac homing sac cfa"
while [ $# -gt 0 ]; do
  case "$1" in
    --designs) designs=$2 ;;
    --iterations) iterations=$2 ;;
    --budget) budget=$2 ;;
    --evaluation-runs) evaluation=$2 ;;
    --seed) seed=$2 ;;
    --missions) missions=$2 ;;
    *) echo "experiment_protocol.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift 2
done
mkdir -p "$dir"
echo "K = $designs designs per method, N = $iterations iterations, B = $budget runs, $evaluation evaluation runs, seed $seed; $(nproc) cores"
for mission in $missions; do
  out="$dir/$mission"
  start=$(date +%s)
  "$studio" experiment "$mission" --designs "$designs" --iterations "$iterations" --budget "$budget" \
    --evaluation-runs "$evaluation" --seed "$seed" --resume -o "$out" >"$dir/$mission.out" 2>"$dir/$mission.log"
  echo
  echo "== $mission: $(( $(date +%s) - start )) s in this call"
  "$studio" summary "$out"
  "$studio" render-boxplot "$out" -o "$out/boxplot.png" >/dev/null
  "$studio" render-tplot "$out" -o "$out/tplot.png" >/dev/null
  echo "pictures: $out/boxplot.png, $out/tplot.png"
done
