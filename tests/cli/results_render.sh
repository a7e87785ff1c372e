#!/usr/bin/env bash
# Every result kept in docs/results opens and renders with this studio: an experiment's t-plot
# (when it has Demonstration-Cho designs), box plot and summary; a Demonstration-Cho design's
# t-plot and reward map; an Objective-Cho design's PFSM, simplified for the arena it records.
# Results made with settings this studio no longer runs are among them (docs/design.md, "How
# the defaults were chosen").
# Usage: results_render.sh STUDIO ROOT
set -uo pipefail
studio=$1 root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passes=0 failures=0

# Under the sanitizer build, LeakSanitizer stops the world at the exit of each of these hundred-odd
# processes, and its tracer thread has crashed doing so on a busy machine ("Tracer caught signal
# 11", twice in a row on one command): that says nothing of the command. Leaks of the same commands
# are checked by cli.commands and the render tests; here AddressSanitizer checks memory errors only.
[ -n "${ASAN_OPTIONS:-}" ] && export ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0"

run() {  # run WHAT -- command...
  local what=$1; shift 2
  if "$@" >/dev/null 2>"$work/err"; then
    passes=$((passes + 1))
  else
    failures=$((failures + 1)); echo "FAIL: $what: $(cat "$work/err")"
  fi
}

while IFS= read -r f; do
  if grep -q '"swarm-mission-studio/experiment"' "$f"; then
    dir=$(dirname "$f")
    grep -q '"t_curve"' "$f" && run "render-tplot $dir" -- "$studio" render-tplot "$dir" -o "$work/t.png"
    run "render-boxplot $dir" -- "$studio" render-boxplot "$dir" -o "$work/box.png"
    run "summary $dir" -- "$studio" summary "$dir"
  elif grep -q '"method": "demo-cho"' "$f"; then
    run "render-tplot $f" -- "$studio" render-tplot "$f" -o "$work/t.png"
    run "render-reward $f" -- "$studio" render-reward "$f" --cell 0.1 --width 300 --height 240 -o "$work/reward.png"
  elif grep -q '"method": "chocolate"' "$f"; then
    # Objective designs of version 1 recorded neither their arena nor its fingerprint: the
    # preset of their mission's name stands in.
    arena=$f
    grep -q '"arena_as_designed"' "$f" || arena="$root/assets/missions/$(sed -n 's/^ "arena": "\(.*\)",$/\1/p' "$f" | tr 'A-Z' 'a-z').json"
    fsm=$(sed -n 's/^  "fsm_config": "\(.*\)",$/\1/p' "$f" | head -1)
    run "render-fsm $f" -- "$studio" render-fsm --arena "$arena" --fsm-config "$fsm" --width 300 --height 240 -o "$work/fsm.png"
  fi
done < <(find "$root/docs/results" -name '*.json' | sort)
echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
