#!/usr/bin/env bash
# Robust design against plain design at equal budgets: for each mission, method and seed,
# `studio design` without and with --robust, then `studio assess` of each design (K
# pseudo-realities x N runs, and N in the design model, from the same seeds). Per mission,
# method and variant: the design model's median and notch, the pseudo-realities' median, the
# drop, and each design's simulations and wall time (what robust design costs).
# Usage: robust_design.sh STUDIO DIR [--missions "sac aac"] [--methods "demo-cho chocolate"]
#          [--seeds "1 2 3 4 5"] [--budget B] [--iterations N] [--realities K] [--runs N]
#   B is Objective-Cho's budget; Demonstration-Cho has N iterations of B / N runs (equal
#   simulations at most). Running it again reuses the designs already in DIR.
set -euo pipefail
studio=$1
dir=$2
shift 2
root=$(cd "$(dirname "$0")/../.." && pwd)
missions="sac aac" methods="demo-cho chocolate" seeds="1 2 3 4 5" budget=5000 iterations=5 realities=10 runs=10
while [ $# -gt 0 ]; do
  case "$1" in
    --missions) missions=$2 ;;
    --methods) methods=$2 ;;
    --seeds) seeds=$2 ;;
    --budget) budget=$2 ;;
    --iterations) iterations=$2 ;;
    --realities) realities=$2 ;;
    --runs) runs=$2 ;;
    *) echo "robust_design.sh: unknown argument $1" >&2; exit 2 ;;
  esac
  shift 2
done
mkdir -p "$dir"
for mission in $missions; do
  for method in $methods; do
    for variant in plain robust; do
      for seed in $seeds; do
        out="$dir/$mission-$method-$variant-$seed.json"
        if [ ! -s "$out" ]; then
          args=(--method "$method" --seed "$seed")
          if [ "$method" = demo-cho ]; then args+=(--iterations "$iterations" --budget $((budget / iterations))); else args+=(--budget "$budget"); fi
          [ "$variant" = robust ] && args+=(--robust)
          "$studio" design "$root/assets/missions/$mission.json" "${args[@]}" -o "$out.part" > /dev/null
          mv "$out.part" "$out"
          rm -f "$out.runs" "$out.part.runs"
        fi
        [ -s "$out.assess" ] || "$studio" assess "$out" --realities "$realities" --runs "$runs" --seed 100000 --json > "$out.assess"
      done
    done
  done
done
python3 - "$dir" "$missions" "$methods" "$seeds" <<'PY'
import json, statistics, sys
folder, missions, methods, seeds = sys.argv[1], sys.argv[2].split(), sys.argv[3].split(), sys.argv[4].split()

def notch(values):
    q = statistics.quantiles(values, n=4, method="inclusive")
    m = statistics.median(values)
    half = 1.58 * (q[2] - q[0]) / len(values) ** 0.5
    return m, m - half, m + half

print("mission\tmethod\tvariant\tdesigns\tdesign_model_median\tnotch_low\tnotch_high\tpseudo_reality_median\tdrop\tdrop_share\tmean_simulations\tmean_seconds")
for mission in missions:
    for method in methods:
        for variant in ("plain", "robust"):
            design, pseudo, sims, secs = [], [], [], []
            for seed in seeds:
                path = f"{folder}/{mission}-{method}-{variant}-{seed}.json"
                result, a = json.load(open(path)), json.load(open(path + ".assess"))
                design += a["design_model"]["scores"]
                pseudo += [s for p in a["pseudo_realities"] for s in p["scores"]]
                sims.append(result.get("runs_used", result.get("budget_used", 0)))
                secs.append(result["seconds"])
            m, low, high = notch(design)
            pm = statistics.median(pseudo)
            share = (m - pm) / abs(m) if m else float("nan")
            print(f"{mission.upper()}\t{method}\t{variant}\t{len(seeds)}\t{m:.1f}\t{low:.1f}\t{high:.1f}\t{pm:.1f}\t{m - pm:.1f}\t{share:.3f}"
                  f"\t{statistics.mean(sims):.0f}\t{statistics.mean(secs):.1f}")
PY
