#!/usr/bin/env bash
# Installs what is missing, builds and runs every test: the normal build, the libFuzzer targets
# for a bounded time each, then the unit tests again under AddressSanitizer +
# UndefinedBehaviorSanitizer.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh" --tests

echo "== build (RelWithDebInfo)"
"$root/scripts/build.sh" build
echo "== tests"
ctest --test-dir "$root/build" --output-on-failure -j2

echo "== build (libFuzzer targets: the core under clang, ASan + UBSan)"
"$root/scripts/build.sh" build-fuzz -DSMS_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++
echo "== fuzz every reader and the REST API (30 s each; scripts/fuzz.sh TARGET SECONDS for longer campaigns)"
ctest --test-dir "$root/build-fuzz" --output-on-failure -j2

echo "== build (ASan + UBSan)"
"$root/scripts/build.sh" build-asan -DSMS_SANITIZE=ON -DSMS_BUILD_BENCH=OFF
echo "== tests under ASan + UBSan"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  LSAN_OPTIONS=suppressions=$root/tests/lsan.supp \
  ctest --test-dir "$root/build-asan" --output-on-failure -j2
