#!/usr/bin/env bash
# Installs what is missing, builds and runs the benchmarks (docs/benchmarks.md explains the
# figures). Pass --quick for a short run.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh" build
"$root/build/tests/bench/sim_bench" "$@"
