#!/usr/bin/env bash
# Demonstration-Cho's two protocols side by side: for every seed and variant, the design
# `studio design --method demo-cho ARENA --iterations N --budget B --seed S --evaluate R`
# (variant "thesis": --protocol thesis; "incremental": the default protocol), then per variant the median held-out score and per design its best t, its
# iterations and how it ended, its simulations, the share of evaluations the run cache served
# and the wall time. Designs already in DIR are not run again (a stopped one is resumed).
# Usage: demo_cho_protocols.sh STUDIO DIR [--seeds "1 2 3 4 5"] [--variants "thesis incremental"]
#        [--arena FILE] [--iterations N] [--budget B] [--evaluate R] [--length S] [--patience K] [--restarts R]
#        [--features KIND] [--threads T] [--features-over end|run|late]
#        [--summary] (only the tables, of the designs DIR holds: nothing is run)
set -euo pipefail
studio=$1
dir=$2
shift 2
root=$(cd "$(dirname "$0")/../.." && pwd)
seeds="1 2 3 4 5" variants="thesis incremental" arena="$root/assets/missions/aac.json"
iterations=10 budget=2000 evaluate=100 length="" patience="" restarts="" features="" threads="" features_over="" summary_only=0
while [ $# -gt 0 ]; do
  case "$1" in
    --summary) summary_only=1; shift; continue ;;
    --seeds) seeds=$2 ;;
    --variants) variants=$2 ;;
    --arena) arena=$2 ;;
    --iterations) iterations=$2 ;;
    --budget) budget=$2 ;;
    --evaluate) evaluate=$2 ;;
    --patience) patience=$2 ;;
    --length) length=$2 ;;
    --restarts) restarts=$2 ;;
    --features) features=$2 ;;
    --threads) threads=$2 ;;
    --features-over) features_over=$2 ;;
    *) echo "demo_cho_protocols.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift 2
done
mkdir -p "$dir"

# A top-level number of a result file (written with one space of indent per level).
top() { sed -n "s/^ \"$2\": \\([-0-9.e+]*\\),\\{0,1\\}$/\\1/p" "$1" | head -1; }
held_out_mean() { awk '/^ "held_out": \{/ {inside = 1} inside && /"mean":/ {gsub(/[",]/, "", $2); print $2; exit}' "$1"; }
complete() { [ -f "$1" ] && grep -q '^ "stopped": false' "$1" && grep -q '^ "held_out"' "$1"; }

echo "$(basename "$arena"), N = $iterations iterations, B = $budget, held-out runs $evaluate, seeds $seeds${features_over:+, features over the $features_over}${length:+, runs of $length s}${restarts:+, restarts $restarts}${features:+, features $features}; $(nproc) cores"
for seed in $seeds; do
  [ "$summary_only" = 1 ] && break
  for variant in $variants; do
    out="$dir/$variant-$seed.json"
    complete "$out" && continue
    args=(design --method demo-cho "$arena" --iterations "$iterations" --budget "$budget" --seed "$seed" --evaluate "$evaluate" -o "$out")
    case "$variant" in
      thesis) args+=(--protocol thesis) ;;
      incremental) ;;
      *) echo "demo_cho_protocols.sh: unknown variant $variant (thesis or incremental)" >&2; exit 2 ;;
    esac
    [ -n "$length" ] && args+=(--length "$length")
    [ -n "$patience" ] && [ "$variant" != thesis ] && args+=(--patience "$patience")
    [ -n "$restarts" ] && [ "$variant" != thesis ] && args+=(--restarts "$restarts")
    [ -n "$threads" ] && args+=(--threads "$threads")
    [ -n "$features_over" ] && args+=(--features-over "$features_over")
    [ -n "$features" ] && args+=(--features "$features")
    [ -f "$out" ] && args+=(--resume "$out")
    "$studio" "${args[@]}" >"$dir/$variant-$seed.out" 2>"$dir/$variant-$seed.log" || true
  done
done

printf '\n%-10s %5s %12s %8s %5s %-12s %11s %11s %7s %9s\n' variant seed held-out "best t" iter end simulations evaluations cached seconds
for variant in $variants; do
  scores=()
  for seed in $seeds; do
    f="$dir/$variant-$seed.json"
    if ! complete "$f"; then printf '%-10s %5s (not complete: see %s)\n' "$variant" "$seed" "$dir/$variant-$seed.log"; continue; fi
    mean=$(held_out_mean "$f")
    scores+=("$mean")
    sims=$(top "$f" runs_used) evals=$(top "$f" evaluations) hits=$(top "$f" cache_hits)
    iter=$(grep -c '"iteration":' "$f")
    end=$(sed -n 's/^ "end": "\(.*\)",$/\1/p' "$f")
    best=$(awk '/^ "best": \{/ {inside = 1} inside && /"t":/ {gsub(/,/, "", $2); print $2; exit}' "$f")
    printf '%-10s %5s %12.1f %8.4f %5d %-12s %11d %11d %6.1f%% %9.0f\n' "$variant" "$seed" "$mean" "$best" $((iter - 1)) "$end" \
      "$sims" "$evals" "$(awk -v h="$hits" -v e="$evals" 'BEGIN {print (e > 0 ? 100 * h / e : 0)}')" "$(top "$f" seconds)"
  done
  for seed in $seeds; do
    f="$dir/$variant-$seed.json"
    complete "$f" || continue
    # Per iteration (events are written with three spaces of indent): the share the cache served, and t.
    shares=$(paste -d' ' <(sed -n 's/^   "cache_hits": \([0-9]*\),$/\1/p' "$f") <(sed -n 's/^   "evaluations": \([0-9]*\),$/\1/p' "$f") |
      awk '{printf "%s%.0f%%", (NR > 1 ? " " : ""), ($2 > 0 ? 100 * $1 / $2 : 0)}')
    curve=$(sed -n 's/^   "t": \([-0-9.e+]*\),$/\1/p' "$f" | awk '{printf "%s%.3f", (NR > 1 ? " " : ""), $1}')
    runs=$(sed -n 's/^   "runs_used": \([0-9]*\),$/\1/p' "$f" | tr '\n' ' ')
    printf '%-10s %5s t per iteration: %s\n%16s simulations by then: %s\n%16s cache share per iteration: %s\n' "$variant" "$seed" "$curve" "" "$runs" "" "$shares"
  done
  if [ ${#scores[@]} -gt 0 ]; then
    median=$(printf '%s\n' "${scores[@]}" | sort -g | awk '{v[NR] = $1} END {print NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}')
    printf '%-10s median held-out score over %d designs: %.1f\n' "$variant" "${#scores[@]}" "$median"
  fi
done
