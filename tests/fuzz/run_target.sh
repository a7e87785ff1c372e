#!/usr/bin/env bash
# Runs one libFuzzer target for SECONDS from its seeds (seeds.sh) and a corpus kept in
# CORPUS/TARGET between runs. A crash fails the test; its input is left as crash-* in CORPUS
# for tests/data/fuzz/TARGET (scripts/fuzz.sh copies it there).
# The test command fuzzes from a fixed seed (-seed=1), so that its runs explore alike;
# FUZZ_SEED=0 (scripts/fuzz.sh) draws one. Usage: run_target.sh FUZZER TARGET SECONDS CORPUS
set -euo pipefail
fuzzer=$1 target=$2 seconds=$3 corpus=$4
here=$(cd "$(dirname "$0")" && pwd)
seeds=$(mktemp -d)
trap 'rm -rf "$seeds"' EXIT
bash "$here/seeds.sh" "$target" "$seeds"
mkdir -p "$corpus/$target" "$corpus/artifacts"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export LSAN_OPTIONS=suppressions=$here/lsan.supp
"$fuzzer" -seed="${FUZZ_SEED:-1}" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$corpus/artifacts/$target-" "$corpus/$target" "$seeds" 2>&1 | grep -E "^#|stat::|ERROR|==[0-9]+==|SUMMARY|crash|Test unit" | tail -25
