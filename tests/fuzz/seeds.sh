#!/usr/bin/env bash
# Fills DIR with the seed inputs of a fuzz target, from the checkout's own files: arenas
# (assets/missions), .argos files, the controllers and weights in the kept results, design
# results and experiments (docs/results), and every input kept under tests/data/fuzz/TARGET.
# Usage: tests/fuzz/seeds.sh TARGET DIR
set -euo pipefail
target=$1
dir=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$dir"
# Each file under a name of its contents, so that files of one name in several folders all count.
copy() { for f in "$@"; do [ -f "$f" ] && cp "$f" "$dir/seed-$(cksum <"$f" | cut -d' ' -f1)"; done; return 0; }
# Every string value of KEY in the JSON files given, one seed file each.
strings_of() {
  local key=$1 n=0
  shift
  grep -ho "\"$key\": \"[^\"]*\"" "$@" 2>/dev/null | sed "s/^\"$key\": \"//; s/\"$//" | sort -u | awk 'NR <= 200' |
    while IFS= read -r line; do n=$((n + 1)); printf '%s' "$line" >"$dir/seed-$key-$n"; done
}
case "$target" in
  arena_json) copy "$root"/assets/missions/*.json "$root"/tests/data/golden/*.json ;;
  argos) copy "$root"/assets/missions/*.argos "$root"/tests/data/argos/*.argos ;;
  fsm_config) strings_of fsm_config "$root"/docs/results/protocols/*.json; strings_of controller "$root"/docs/results/*/*/experiment.json ;;
  weights) grep -ho '"controller": "[-0-9. ]*"' "$root"/docs/results/*/*/experiment.json | sed 's/^"controller": "//; s/"$//' | sort -u | awk 'NR <= 50' |
             while IFS= read -r w; do printf '%s' "$w" >"$dir/seed-weights-$(printf '%s' "$w" | cksum | cut -d' ' -f1)"; done ;;
  demo_cho_result) copy "$root"/docs/results/protocols/*.json ;;
  experiment) copy "$root"/docs/results/*/*/experiment.json ;;
  charts) copy "$root"/docs/results/protocols/thesis-1.json "$root"/docs/results/*/*/experiment.json ;;
  *) echo "seeds.sh: no fuzz target $target" >&2; exit 2 ;;
esac
copy "$root"/tests/data/fuzz/"$target"/*
[ -n "$(ls -A "$dir")" ] || { echo "seeds.sh: no seed input for $target" >&2; exit 1; }
