#!/usr/bin/env bash
# Installs what is missing, builds and runs a benchmark (docs/benchmarks.md explains the
# figures). Usage: scripts/bench.sh [sim|phases|design|server|render|cluster|experiment|protocols|hull|startup|reality|robust] [ARGS...]
#   sim     the simulator: ms per run, runs per second, scaling (sim --quick: fewer runs)
#   phases  where a run's time goes (sensing, controllers, physics, objective) on hand-written
#           and uniformly sampled PFSMs, and the least time the physics alone allows a design
#           (phases --quick: fewer samples)
#   design  Objective-Cho with a budget of 10,000 on AAC and SCA against random search and the
#           hand-written controllers (design --quick: 2,000 runs; --budget B, --designs K,
#           --mission aac|sca, --test-type T for irace's race test)
#   server  `studio serve` under wrk on loopback: requests per second and p99 latency of
#           reading and editing an arena with 50 connections, against GET /api/v1/info
#           (server SECONDS: the length of each load, default 10)
#   render  the off-screen renderer: first frame, warm 800 x 800 snapshots with PNG
#   cluster the same design on the thread pool and under mpirun with 2 and 3 ranks, then the
#           expected scaling on P cores from the race's batches, the run time and message
#           sizes (cluster BUDGET: the design's budget, default 2,000)
#   experiment  the thesis's experiment at a reduced scale on AAC, Homing, SAC and CFA (K = 5,
#           N = 10, B = 2,000; hours): medians and notches per method, box plots, t-plots in
#           DIR (experiment [DIR] [--designs K --iterations N --budget B --missions "..."];
#           DIR defaults to experiments/; running it again resumes)
#   protocols  Demonstration-Cho's incremental protocol against the thesis's on AAC: for each
#           seed and variant, `studio design --method demo-cho ... --iterations 10 --budget 2000
#           --evaluate 100`, then per variant the median held-out score, and per design its best
#           t, iterations, simulations, cache share and wall time (protocols [DIR] [--seeds "1 2
#           3 4 5"] [--variants "thesis incremental"] [--iterations N] [--budget B] [--length S]
#           [--features-over run]; DIR defaults to protocols/; running it again resumes; 10-25
#           minutes a design at 10 x 2,000 on 2 cores)
#   hull    where a Demonstration-Cho design's t stopped: per iteration, how many designs of
#           other runs on the arena score above its support under its w, and the lowest t one
#           of them gives (hull [--controllers FILE] ARENA TARGET.json OTHER.json...; nothing
#           is simulated but FILE's controllers, one --fsm-config a line: their distance to the
#           demonstrations' features over 10 runs, and the t of everything pooled)
#   reality every design of the reduced experiment (docs/results/reduced-experiment) assessed in
#           pseudo-realities: per mission and method the medians in the design model and in
#           pseudo-reality and the drop (reality [--realities K] [--runs N] [--seed S] [DIR...];
#           about 5 minutes on 2 cores)
#   robust  robust design against plain design at equal budgets on SAC and AAC, Objective-Cho
#           and Demonstration-Cho, each design assessed in 10 pseudo-realities: medians, notches,
#           drops, simulations and seconds per design (robust [DIR] [--missions "sac aac"]
#           [--methods "demo-cho chocolate"] [--seeds "1 2 3 4 5"] [--budget B] [--iterations N];
#           DIR defaults to robust/; running it again reuses its designs; about 2 minutes a design
#           at B = 3,000 on 2 cores)
#   startup how long commands take to start: --help, simulate of one tick and of one 120-s run,
#           a snapshot, against /bin/true (startup [RUNS], default 50)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
which=${1:-sim}
shift || true
case "$which" in
  sim | phases | design | server | render | cluster | experiment | protocols | hull | startup | reality | robust) ;;
  *) echo "usage: scripts/bench.sh [sim|phases|design|server|render|cluster|experiment|protocols|hull|startup|reality|robust] [ARGS...]" >&2; exit 2 ;;
esac
"$root/scripts/setup.sh" --tests
"$root/scripts/build.sh" build
if [ "$which" = server ]; then
  exec bash "$root/tests/bench/server_load.sh" "$root/build/studio/studio" "$@"
fi
if [ "$which" = experiment ]; then
  dir=experiments
  if [ $# -gt 0 ] && [ "${1#--}" = "$1" ]; then dir=$1; shift; fi
  exec bash "$root/tests/bench/experiment_protocol.sh" "$root/build/studio/studio" "$dir" "$@"
fi
if [ "$which" = protocols ]; then
  dir=protocols
  if [ $# -gt 0 ] && [ "${1#--}" = "$1" ]; then dir=$1; shift; fi
  exec bash "$root/tests/bench/demo_cho_protocols.sh" "$root/build/studio/studio" "$dir" "$@"
fi
if [ "$which" = reality ]; then
  exec bash "$root/tests/bench/reality_gap.sh" "$root/build/studio/studio" "$root" "$@"
fi
if [ "$which" = robust ]; then
  dir=robust
  if [ $# -gt 0 ] && [ "${1#--}" = "$1" ]; then dir=$1; shift; fi
  exec bash "$root/tests/bench/robust_design.sh" "$root/build/studio/studio" "$dir" "$@"
fi
if [ "$which" = startup ]; then
  exec bash "$root/tests/bench/startup.sh" "$root/build/studio/studio" "$@"
fi
if [ "$which" = hull ]; then
  exec "$root/build/tests/bench/hull_probe" "$@"
fi
if [ "$which" = cluster ]; then
  bash "$root/tests/bench/cluster_scaling.sh" "$root/build/studio/studio" "$root" "$@"
  echo
  exec "$root/build/tests/bench/cluster_model" --budget "${1:-2000}"
fi
exec "$root/build/tests/bench/${which}_bench" "$@"
