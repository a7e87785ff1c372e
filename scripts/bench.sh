#!/usr/bin/env bash
# Installs what is missing, builds and runs a benchmark (docs/benchmarks.md explains the
# figures). Usage: scripts/bench.sh [sim|design] [ARGS...]
#   sim     the simulator: ms per run, runs per second, scaling (sim --quick: fewer runs)
#   design  Objective-Cho with a budget of 10,000 on AAC and SCA against random search and the
#           hand-written controllers (design --quick: 2,000 runs; --budget B, --designs K)
#   server  `studio serve` under wrk on loopback: requests per second and p99 latency of
#           reading and editing an arena with 50 connections, against GET /api/v1/info
#           (server SECONDS: the length of each load, default 10)
#   render  the off-screen renderer: first frame, warm 800 x 800 snapshots with PNG
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
which=${1:-sim}
shift || true
case "$which" in
  sim | design | server | render) ;;
  *) echo "usage: scripts/bench.sh [sim|design|server|render] [ARGS...]" >&2; exit 2 ;;
esac
"$root/scripts/setup.sh" --tests
"$root/scripts/build.sh" build
if [ "$which" = server ]; then
  exec bash "$root/tests/bench/server_load.sh" "$root/build/studio/studio" "$@"
fi
exec "$root/build/tests/bench/${which}_bench" "$@"
