#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan, in build-fuzz/) and fuzzes one of them
# for SECONDS, keeping its corpus in build-fuzz/tests/fuzz/corpus/TARGET between campaigns.
# A crash's input is copied to tests/data/fuzz/TARGET/, which the tests replay once the fault is
# fixed (tests/unit/test_fuzz_replay.cpp; rest: tests/server/test_rest_replay.cpp).
# Usage: scripts/fuzz.sh TARGET [SECONDS]
# TARGET: arena_json, argos, fsm_config, weights, demo_cho_result, experiment, charts, rest (or all)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
target=${1:?usage: scripts/fuzz.sh TARGET [SECONDS]}
seconds=${2:-600}
targets=(arena_json argos fsm_config weights demo_cho_result experiment charts rest)
if [ "$target" = all ]; then selected=("${targets[@]}"); else selected=("$target"); fi
for t in "${selected[@]}"; do
  printf '%s\n' "${targets[@]}" | grep -qx "$t" || { echo "fuzz.sh: no target $t (${targets[*]})" >&2; exit 2; }
done
"$root/scripts/setup.sh" --tests
"$root/scripts/build.sh" build-fuzz -DSMS_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++
corpus="$root/build-fuzz/tests/fuzz/corpus"
status=0
for t in "${selected[@]}"; do
  echo "== fuzz $t for $seconds s"
  if ! FUZZ_SEED=${FUZZ_SEED:-0} bash "$root/tests/fuzz/run_target.sh" "$root/build-fuzz/tests/fuzz/fuzz_$t" "$t" "$seconds" "$corpus"; then
    status=1
    mkdir -p "$root/tests/data/fuzz/$t"
    for crash in "$corpus/artifacts/$t-"*; do
      [ -f "$crash" ] && cp "$crash" "$root/tests/data/fuzz/$t/" && echo "fuzz.sh: kept $(basename "$crash") in tests/data/fuzz/$t/"
    done
  fi
done
exit $status
