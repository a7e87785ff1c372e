#!/usr/bin/env bash
# Draws docs/results/pfsm-views: an AAC, a CFA and a SAC Demonstration-Cho design of the
# reduced experiment (docs/results/reduced-experiment-protocols) as designed, simplified for
# its arena, and as 10 runs use it. Usage: scripts/render-pfsm-views.sh [STUDIO [OUT]]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
studio=${1:-$root/build/studio/studio}
out=${2:-$root/docs/results/pfsm-views}
mkdir -p "$out"
for spec in aac:4 cfa:3 sac:1; do
  mission=${spec%:*} k=${spec#*:}
  name=$(tr '[:lower:]' '[:upper:]' <<<"$mission")
  fsm=$(python3 -c '
import json, sys
designs = json.load(open(sys.argv[1]))["designs"]
print(next(d["controller"] for d in designs if d["method"] == "demo-cho" and d["design"] == int(sys.argv[2])))' \
    "$root/docs/results/reduced-experiment-protocols/$mission/experiment.json" "$k")
  arena="$root/assets/missions/$mission.json"
  "$studio" render-fsm --fsm-config "$fsm" --title "$name design $k as designed" -o "$out/$mission-demo-cho-$k-original.png" >/dev/null
  "$studio" render-fsm --fsm-config "$fsm" --arena "$arena" --title "$name design $k" -o "$out/$mission-demo-cho-$k-simplified.png" >/dev/null
  "$studio" render-fsm --fsm-config "$fsm" --arena "$arena" --usage "$arena" --runs 10 --title "$name design $k, as 10 runs use it" \
    -o "$out/$mission-demo-cho-$k-usage.png" >/dev/null
  echo "wrote $out/$mission-demo-cho-$k-{original,simplified,usage}.png"
done
