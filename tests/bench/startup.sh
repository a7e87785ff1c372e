#!/usr/bin/env bash
# How long a studio command takes to start: mean wall milliseconds per process over
# RUNS runs each of an empty process (/bin/true, the baseline), `studio --help`, `studio simulate`
# of one tick, one 120-s AAC run (what R irace's target runner does per experiment), and one
# arena snapshot (the only one here that loads OSMesa); then start-up as a share of the 120-s run.
# Usage: startup.sh STUDIO [RUNS]
set -euo pipefail
studio=$1
runs=${2:-50}
root=$(cd "$(dirname "$0")/../.." && pwd)
arena="$root/assets/missions/aac.json"
explore="--nstates 1 --s0 0 --rwm0 50"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# Mean wall milliseconds per run of the command.
per_run() {
  local start end
  start=$(date +%s%N)
  for _ in $(seq "$runs"); do "$@" >/dev/null; done
  end=$(date +%s%N)
  awk -v ns=$((end - start)) -v n="$runs" 'BEGIN {printf "%.2f", ns / n / 1e6}'
}

"$studio" --help >/dev/null  # warm the page cache
empty=$(per_run /bin/true)
help=$(per_run "$studio" --help)
tick=$(per_run "$studio" simulate "$arena" --fsm-config "$explore" --length 0.1)
run=$(per_run "$studio" simulate "$arena" --fsm-config "$explore" --length 120)
picture=$(per_run "$studio" render "$arena" -o "$out/snapshot.png")
echo "$(nproc) cores, $runs runs each; mean wall ms per process"
printf '%-34s %9s %12s\n' command ms "x /bin/true"
for row in "/bin/true:$empty" "studio --help:$help" "studio simulate (one tick):$tick" "studio simulate (one 120-s run):$run" \
           "studio render (a snapshot):$picture"; do
  printf '%-34s %9s %12.1f\n' "${row%%:*}" "${row##*:}" "$(awk -v a="${row##*:}" -v b="$empty" 'BEGIN {print a / b}')"
done
awk -v t="$tick" -v r="$run" 'BEGIN {printf "start-up (one tick) is %.0f%% of a 120-s AAC run, the run itself %.2f ms\n", 100 * t / r, r - t}'
