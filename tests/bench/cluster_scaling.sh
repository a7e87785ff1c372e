#!/usr/bin/env bash
# The same Objective-Cho design (AAC, 20 robots, 120-s runs) on the thread pool and under
# mpirun with 2 and 3 ranks on this machine: wall time, its ratio to the thread pool's, and
# whether the design came out identical (it must). On a 2-core machine more ranks cannot be
# faster; this measures the cost of MPI, docs/cluster.md says what to expect on a cluster.
# Usage: cluster_scaling.sh STUDIO SOURCE_DIR [BUDGET]
set -euo pipefail
studio=$1
src=$2
budget=${3:-2000}
command -v mpirun >/dev/null || { echo "mpirun not installed (scripts/setup.sh installs Open MPI)" >&2; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_btl=self,vader,tcp OMPI_MCA_btl_tcp_if_include=lo OMPI_MCA_oob_tcp_if_include=lo
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
design=(design --method chocolate "$src/assets/missions/aac.json" --budget "$budget" --seed 1)

timeless() { grep -v '"seconds":' "$1"; }
# run LABEL COMMAND...: wall time of the whole command (mpirun's start included)
run() {
  local label=$1; shift
  local start end
  start=$(date +%s.%N)
  "$@" -o "$work/$label.json" >"$work/$label.out" 2>"$work/$label.err"
  end=$(date +%s.%N)
  echo "$end - $start" | bc
}
echo "Objective-Cho on AAC, budget $budget, seed 1; $(nproc) cores"
pool=$(run pool "$studio" "${design[@]}")
printf '%-58s %8s %8s %s\n' "evaluator" "wall s" "ratio" "design"
printf '%-58s %8.1f %8.2f %s\n' "thread pool, $(nproc) threads (baseline)" "$pool" 1 "-"
report() {  # report LABEL DESCRIPTION
  local t
  t=$(run "$1" "${@:3}")
  local same="identical"
  cmp -s <(timeless "$work/pool.json") <(timeless "$work/$1.json") || same="DIFFERENT"
  printf '%-58s %8.1f %8.2f %s\n' "$2" "$t" "$(echo "$t / $pool" | bc -l)" "$same"
  grep "runs went to" "$work/$1.err" | sed 's/^studio: /    /'
}
report two "mpirun -n 2 (1 worker bound to 1 core)" mpirun -n 2 "$studio" "${design[@]}"
report two-free "mpirun -n 2 --bind-to none (1 worker, 2 threads)" mpirun -n 2 --bind-to none "$studio" "${design[@]}"
report three "mpirun -n 3 --oversubscribe (2 workers x 2 threads)" mpirun -n 3 --oversubscribe "$studio" "${design[@]}"
report three-one "mpirun -n 3 --oversubscribe, --threads 1 (2 x 1 thread)" mpirun -n 3 --oversubscribe "$studio" "${design[@]}" --threads 1
