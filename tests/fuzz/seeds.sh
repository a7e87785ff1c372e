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
# One HTTP request as a client sends it: METHOD TARGET [BODY [EXTRA-HEADER]].
request() {
  local body=${3-} header=${4-}
  {
    printf '%s %s HTTP/1.1\r\nHost: 127.0.0.1\r\n' "$1" "$2"
    [ -n "$header" ] && printf '%s\r\n' "$header"
    [ -n "$body" ] && printf 'Content-Type: application/json\r\n'
    printf 'Content-Length: %d\r\n\r\n%s' "$(printf '%s' "$body" | wc -c)" "$body"
  } >"$dir/seed-rest-$(printf '%s %s %s %s' "$1" "$2" "$body" "$header" | cksum | cut -d' ' -f1)"
}
# Every route of docs/openapi.yaml, with the bodies of its examples; arena 1 and job 1 exist
# once the inputs that create them have run (one server serves a whole campaign).
rest_seeds() {
  local arena fsm="--nstates 1 --s0 0 --rwm0 50"
  arena=$(tr -d '\n' <"$root/assets/missions/aac.json")
  request GET /api/v1/info
  request GET /api/v1/openapi.yaml
  request GET /api/v1/presets
  request POST /api/v1/arenas '{"preset": "aac"}'
  request POST /api/v1/arenas '{"preset": "cfa", "name": "spread"}'
  request POST /api/v1/arenas "$arena"
  request GET /api/v1/arenas
  request GET /api/v1/arenas/1
  request PUT /api/v1/arenas/1 "{\"arena\": $arena}" 'If-Match: "1"'
  request PATCH /api/v1/arenas/1 '{"mission": {"robots": 20, "length_s": 120}}' 'If-Match: "1"'
  request DELETE /api/v1/arenas/2 "" 'If-Match: "1"'
  request GET /api/v1/arenas/1/revisions
  request GET /api/v1/arenas/1/revisions/1
  request GET "/api/v1/arenas/1/export.argos?fsm_config=--nstates%201%20--s0%200%20--rwm0%2050"
  request GET /api/v1/arenas/1/export.json
  request POST /api/v1/arenas/1/builds '{"name": "my_arena"}'
  request GET /api/v1/builds
  request GET /api/v1/builds/my_arena.argos
  request POST "/api/v1/import" "$(cat "$root/tests/data/argos/"*.argos 2>/dev/null | head -c 4000)" 'Content-Type: application/xml'
  request POST /api/v1/arenas/1/patches '{"area": {"kind": "disk", "center": [0.4, 0.1], "diameter": 0.3}, "color": "black"}' 'If-Match: "1"'
  request POST /api/v1/arenas/1/obstacles '{"center": [0.4, 0.1], "length": 0.3, "orientation_deg": 0}' 'If-Match: "2"'
  request PATCH /api/v1/arenas/1/patches/1 '{"center": [0.4, 0.1]}' 'If-Match: "3"'
  request DELETE /api/v1/arenas/1/patches/1 "" 'If-Match: "3"'
  request POST /api/v1/arenas/1/demonstrations '{"robots": [[0, 0, 0], [0.1, 0.2, 90]]}' 'If-Match: "4"'
  request GET "/api/v1/arenas/1/snapshot.png?width=64&height=64"
  request POST /api/v1/simulate "{\"arena_id\": 1, \"fsm_config\": \"$fsm\", \"seed\": 3, \"runs\": 2, \"length_s\": 1, \"robots\": 5}"
  request POST /api/v1/simulate "{\"arena\": $arena, \"fsm_config\": \"$fsm\", \"length_s\": 1, \"trace\": true}"
  request POST /api/v1/jobs '{"method": "demo-cho", "arena_id": 1, "iterations": 2, "budget": 100, "seed": 1}'
  request POST /api/v1/jobs '{"method": "chocolate", "arena_id": 1, "budget": 100, "seed": 1, "length_s": 5}'
  request GET /api/v1/jobs
  request GET /api/v1/jobs/1
  request POST /api/v1/jobs/1/cancel
  request POST /api/v1/jobs/1/restart
  request GET /api/v1/jobs/1/result
  request GET "/api/v1/jobs/1/tplot.png?x=simulations&width=64&height=64"
  request GET /api/v1/jobs/1/fsm.png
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
  rest) rest_seeds ;;
  *) echo "seeds.sh: no fuzz target $target" >&2; exit 2 ;;
esac
copy "$root"/tests/data/fuzz/"$target"/*
[ -n "$(ls -A "$dir")" ] || { echo "seeds.sh: no seed input for $target" >&2; exit 1; }
