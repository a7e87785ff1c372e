#!/usr/bin/env bash
# Runs the real irace R package (Debian r-cran-irace) against `studio simulate` on AAC with a
# small budget, then checks that the best configuration it reports is a valid controller.
# The budget is small and irace runs two iterations (its default, 2 + log2 of the parameters,
# needs at least 1,350 experiments): 400 experiments took 57 s with both cores busy with other
# work (1,400 in irace's default iterations took 209 s there), well within the test's limit.
# Usage: tests/irace/run-irace.sh STUDIO [MAX_EXPERIMENTS] [LENGTH_S]
# Exits 77 (skipped) when R or irace is not installed.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
studio=$(realpath "$1")
budget=${2:-400}
export SMS_IRACE_LENGTH=${3:-3}
if ! command -v Rscript >/dev/null || ! Rscript -e 'quit(status = !requireNamespace("irace", quietly = TRUE))' 2>/dev/null; then
  echo "skipped: the irace R package is not installed (apt-get install r-cran-irace)"
  exit 77
fi
irace=$(Rscript -e 'cat(system.file("bin", "irace", package = "irace"))')
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$here/scenario.txt" "$here/parameters-chocolate.txt" "$here/target-runner" "$work/"
realpath "$here/../../assets/missions/aac.json" >"$work/instances.txt"
echo "nbIterations = 2" >>"$work/scenario.txt"
cd "$work"
SMS_STUDIO=$studio "$irace" --scenario scenario.txt --max-experiments "$budget" --parallel 2 --exec-dir "$work" >irace.log 2>&1 || {
  tail -30 irace.log
  exit 1
}
best=$(awk '/# Best configurations as commandlines/ {getline; $1 = ""; print; exit}' irace.log)
if [ -z "$best" ]; then
  echo "irace reported no best configuration"; tail -30 irace.log; exit 1
fi
echo "irace's best: $best"
# shellcheck disable=SC2086
"$studio" simulate "$(cat instances.txt)" --seed 1 --length "$SMS_IRACE_LENGTH" --fsm-config $best | tail -1
