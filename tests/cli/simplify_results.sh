#!/usr/bin/env bash
# Every design kept in docs/results, simplified for its mission's arena (`studio simplify`):
# the simplified text is a valid controller, and where something was removed the two
# controllers' scores are identical over 20 seeds when the simplifier says the random draws are
# the same, and alike over RUNS seeds (100) otherwise: the means within 3 standard errors of
# their difference, and the rank-sum tests not rejecting at the 1% level -- family-wise, with
# Holm's correction over the designs compared, since twenty tests at 1% each would reject one
# in five times by chance alone (the seeds are fixed: 1..RUNS).
# Prints, per design changed, the states and transitions before and after.
# Usage: simplify_results.sh STUDIO ROOT [RUNS]
set -euo pipefail
studio=$1 root=$2 runs=${3:-100}
failures=0 designs=0 changed=0
declare -A done
tests=$(mktemp)
trap 'rm -f "$tests"' EXIT

field() { sed -n "s/^ \"$1\": \\(.*\\),\\{0,1\\}$/\\1/p" | head -1 | tr -d ','; }

check_design() {
  local arena=$1 fsm=$2 out check
  [ -n "${done[$arena|$fsm]:-}" ] && return 0
  done[$arena|$fsm]=1
  designs=$((designs + 1))
  if ! out=$("$studio" simplify "$arena" --fsm-config "$fsm" --json); then
    echo "FAIL: studio simplify $arena --fsm-config \"$fsm\""; failures=$((failures + 1)); return 0
  fi
  grep -q '^ "removed": \[\]' <<<"$out" && return 0
  changed=$((changed + 1))
  local simplified states transitions same
  simplified=$(field fsm_config <<<"$out" | sed 's/^"//; s/"$//')
  states=$(tr -d '\n ' <<<"$out" | sed -n 's/.*"states":\[\([0-9]*\),\([0-9]*\)\].*/\1 -> \2/p')
  transitions=$(tr -d '\n ' <<<"$out" | sed -n 's/.*"transitions":\[\([0-9]*\),\([0-9]*\)\].*/\1 -> \2/p')
  same=$(field same_random_draws <<<"$out")
  if ! "$studio" simulate "$arena" --fsm-config "$simplified" --length 0.1 >/dev/null; then
    echo "FAIL: the simplified controller does not run: $simplified"; failures=$((failures + 1)); return 0
  fi
  local seeds=$runs
  [ "$same" = true ] && seeds=$((runs < 20 ? runs : 20))
  check=$("$studio" simplify "$arena" --fsm-config "$fsm" --check "$seeds" --threads 2 --json) || true
  local flat identical difference error p
  flat=$(tr -d '\n ' <<<"$check")
  identical=$(grep -o '"identical":[a-z]*' <<<"$flat" | cut -d: -f2)
  difference=$(grep -o '"difference":[-0-9.e+]*' <<<"$flat" | cut -d: -f2)
  error=$(grep -o '"standard_error":[-0-9.e+]*' <<<"$flat" | cut -d: -f2)
  p=$(grep -o '"rank_sum_p":[-0-9.e+]*' <<<"$flat" | cut -d: -f2)
  printf '%-10s states %-7s transitions %-8s same draws %-5s -> identical %-5s difference %8.2f (standard error %.2f), rank-sum p %.4f\n' \
    "$(basename "$arena" .json)" "$states" "$transitions" "$same" "$identical" "$difference" "$error" "$p"
  if [ "$same" = true ]; then
    [ "$identical" = true ] || { echo "FAIL: the same random draws, yet the runs differ: $fsm"; failures=$((failures + 1)); }
    return 0
  fi
  if ! awk -v d="$difference" -v e="$error" 'BEGIN {exit !((d < 0 ? -d : d) <= 3 * e)}'; then
    echo "FAIL: the means differ by more than 3 standard errors: $fsm"; failures=$((failures + 1))
  fi
  printf '%s\t%s\n' "$p" "$fsm" >>"$tests"
}

# Holm: the k-th smallest of m p-values against 0.01 / (m - k + 1), until the first that passes.
holm_rejections() {
  sort -g "$tests" | awk -F'\t' -v m="$(wc -l <"$tests")" '{ if ($1 < 0.01 / (m - NR + 1)) print "FAIL: the rank-sum test rejects (Holm, family-wise 1%): p " $1 ": " $2; else exit }'
}

for experiment in "$root"/docs/results/*/*/experiment.json; do
  mission=$(sed -n 's/^ "arena": "\(.*\)",$/\1/p' "$experiment" | head -1 | tr '[:upper:]' '[:lower:]')
  arena="$root/assets/missions/$mission.json"
  [ -f "$arena" ] || continue
  while IFS= read -r fsm; do check_design "$arena" "$fsm"; done < <(grep -o '"controller": "--nstates[^"]*"' "$experiment" | sed 's/^"controller": "//; s/"$//')
done
for result in "$root"/docs/results/protocols/*.json "$root"/docs/results/features-over-run/*.json "$root"/docs/results/reference-start-protocols/*.json; do
  while IFS= read -r fsm; do check_design "$root/assets/missions/aac.json" "$fsm"; done < <(grep -o '"fsm_config": "--nstates[^"]*"' "$result" | sed 's/^"fsm_config": "//; s/"$//' | sort -u)
done
rejected=$(holm_rejections)
[ -n "$rejected" ] && echo "$rejected" && failures=$((failures + $(wc -l <<<"$rejected")))
echo "$designs designs, $changed simplified ($(wc -l <"$tests") compared in distribution), $failures failures"
[ "$failures" = 0 ] && [ "$designs" -gt 0 ]
