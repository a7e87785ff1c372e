#!/usr/bin/env bash
# Installs what is missing, builds and runs a benchmark (docs/benchmarks.md explains the
# figures). Usage: scripts/bench.sh [sim|design] [ARGS...]
#   sim     the simulator: ms per run, runs per second, scaling (sim --quick: fewer runs)
#   design  Objective-Cho with a budget of 10,000 on AAC and SCA against random search and the
#           hand-written controllers (design --quick: 2,000 runs; --budget B, --designs K)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
which=${1:-sim}
shift || true
case "$which" in
  sim | design) ;;
  *) echo "usage: scripts/bench.sh [sim|design] [ARGS...]" >&2; exit 2 ;;
esac
"$root/scripts/setup.sh"
"$root/scripts/build.sh" build
exec "$root/build/tests/bench/${which}_bench" "$@"
