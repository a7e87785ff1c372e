#!/usr/bin/env bash
# The studio under Open MPI's mpirun, as a cluster user runs it: the same designs as the
# thread pool with 2 and 3 ranks, a worker killed or frozen mid-design ends the job with a
# clear error (never a hang), SIGUSR1 stops with a partial result, bad input is refused once.
# Usage: test_mpi.sh STUDIO_BINARY SOURCE_DIR. Skipped (77) without mpirun.
set -uo pipefail
studio=$1
src=$2
command -v mpirun >/dev/null || { echo "mpirun not installed (scripts/setup.sh --tests installs Open MPI)"; exit 77; }
# mpirun refuses root unless told; CI runs as root. --oversubscribe: 3 ranks on 2 cores.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# The loopback TCP and shared-memory transports only: no probing of other interfaces.
export OMPI_MCA_btl=self,vader,tcp OMPI_MCA_btl_tcp_if_include=lo OMPI_MCA_oob_tcp_if_include=lo
work=$(mktemp -d)
trap 'pkill -KILL -f "$work" 2>/dev/null; rm -rf "$work"' EXIT
failures=0
passes=0
pass() { passes=$((passes + 1)); }
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
mpi() { local n=$1; shift; timeout 300 mpirun -n "$n" --oversubscribe "$studio" "$@"; }
aac="$src/assets/missions/aac.json"

# A result without its wall time, for comparing designs run on different evaluators.
timeless() { grep -v '"seconds":' "$1"; }
same_design() {  # same_design WHAT FILE_A FILE_B
  if [ -s "$2" ] && [ -s "$3" ] && cmp -s <(timeless "$2") <(timeless "$3"); then pass; else
    fail "$1: $(basename "$2") and $(basename "$3") differ"; diff <(timeless "$2") <(timeless "$3") | head -5; fi
}

# demo-cho: the incremental protocol (its run cache on rank 0, above the evaluator), and the thesis's.
# robust-*: every run in the pseudo-reality its seed draws, the reality model crossing the wire.
for method in chocolate evostick demo-cho demo-cho-thesis robust-chocolate robust-demo-cho; do
  args=(design --method "${method#robust-}" "$aac" --budget 240 --iterations 3 --seed 11 --length 20)
  args[2]="${args[2]%-thesis}"
  [ "$method" = demo-cho-thesis ] && args+=(--protocol thesis)
  [ "${method#robust-}" != "$method" ] && args+=(--robust)
  "$studio" "${args[@]}" -o "$work/$method-pool.json" >/dev/null 2>"$work/err" || { fail "$method on the thread pool"; cat "$work/err"; }
  for ranks in 2 3; do
    mpi "$ranks" "${args[@]}" -o "$work/$method-$ranks.json" >"$work/out" 2>"$work/err" || {
      fail "$method with $ranks ranks: exit $?"; cat "$work/err"; }
    same_design "$method, thread pool vs $ranks ranks" "$work/$method-pool.json" "$work/$method-$ranks.json"
  done
done
for ranks in 2 3; do
  cmp -s "$work/demo-cho-pool.runs" "$work/demo-cho-$ranks.runs" && pass || fail "the run cache differs between the thread pool and $ranks ranks"
done

# studio experiment unchanged under mpirun
exp=(experiment aac --designs 1 --iterations 2 --budget 80 --seed 2 --length 10)
"$studio" "${exp[@]}" -o "$work/exp-pool" >/dev/null 2>&1 || fail "experiment on the thread pool"
mpi 3 "${exp[@]}" -o "$work/exp-3" >/dev/null 2>"$work/err" || { fail "experiment with 3 ranks"; cat "$work/err"; }
for f in scores.csv t_curves.csv; do
  cmp -s "$work/exp-pool/$f" "$work/exp-3/$f" && pass || fail "experiment $f differs between the thread pool and 3 ranks"
done

# Bad input: refused by rank 0 with one message, the workers end with it, no hang.
mpi 3 design --method chocolate "$work/missing.json" --budget 100 -o "$work/x.json" >"$work/out" 2>"$work/err"
code=$?
[ "$code" -ne 0 ] && [ "$code" -ne 124 ] && pass || fail "a missing arena under mpirun: exit $code"
[ "$(grep -c 'cannot read' "$work/err")" -eq 1 ] && pass || { fail "the error is said once"; cat "$work/err"; }

# pid_of_rank OUTPUT RANK: the process of that rank in the job writing OUTPUT
pid_of_rank() {
  for p in $(pgrep -f -- "$1"); do
    if grep -qx "OMPI_COMM_WORLD_RANK=$2" <<<"$(tr '\0' '\n' <"/proc/$p/environ" 2>/dev/null)"; then echo "$p"; return; fi
  done
}
# start_long OUTPUT [options]: a design long enough to be interfered with, in the background
start_long() {
  local out=$1; shift
  timeout 120 mpirun -n 3 --oversubscribe "$studio" design --method chocolate "$aac" --budget 20000 --seed 4 --length 30 \
    -o "$out" "$@" >"$out.log" 2>&1 &
  job=$!
  for _ in $(seq 100); do grep -q "runs" "$out.log" 2>/dev/null && return; sleep 0.2; done
}
seconds_since() { echo $(( $(date +%s) - $1 )); }

# A worker killed with SIGKILL: mpirun ends the job and names the rank.
start_long "$work/killed.json"
victim=$(pid_of_rank "$work/killed.json" 1)
if [ -n "$victim" ]; then
  kill -KILL "$victim"
  t0=$(date +%s); wait "$job"; code=$?
  [ "$code" -ne 0 ] && [ "$code" -ne 124 ] && pass || fail "a killed worker: exit $code"
  [ "$(seconds_since "$t0")" -lt 30 ] && pass || fail "a killed worker: the job took $(seconds_since "$t0") s to end"
  grep -q "rank 1" "$work/killed.json.log" && pass || { fail "the message names rank 1"; cat "$work/killed.json.log"; }
else
  fail "no rank 1 process found to kill"; wait "$job"
fi

# A frozen worker (SIGSTOP): rank 0 gives up after --worker-timeout and says which rank.
start_long "$work/frozen.json" --worker-timeout 3
victim=$(pid_of_rank "$work/frozen.json" 2)
if [ -n "$victim" ]; then
  kill -STOP "$victim"
  t0=$(date +%s); wait "$job"; code=$?
  [ "$code" -eq 4 ] && pass || fail "a frozen worker: exit $code, wanted 4"
  [ "$(seconds_since "$t0")" -lt 30 ] && pass || fail "a frozen worker: the job took $(seconds_since "$t0") s to end"
  grep -q "MPI rank 2 did not answer for 3 s" "$work/frozen.json.log" && pass || { fail "the message names rank 2"; cat "$work/frozen.json.log"; }
  for _ in $(seq 50); do kill -0 "$victim" 2>/dev/null || break; sleep 0.2; done
  ! kill -0 "$victim" 2>/dev/null && pass || { fail "the frozen worker was left running"; kill -KILL "$victim"; }
else
  fail "no rank 2 process found to freeze"; wait "$job"
fi

# SIGUSR1 to mpirun reaches rank 0: the design stops and writes its partial result.
start_long "$work/stopped.json"
launcher=""
for p in $(pgrep -f -- "$work/stopped.json"); do
  case "$(cat "/proc/$p/comm" 2>/dev/null)" in mpirun | orterun) launcher=$p ;; esac
done
[ -n "$launcher" ] && kill -USR1 "$launcher" || fail "no mpirun process found"
wait "$job"; code=$?
[ "$code" -ne 124 ] && pass || fail "SIGUSR1: the job did not end"
grep -q '"stopped": true' "$work/stopped.json" 2>/dev/null && pass || { fail "SIGUSR1: no partial result"; cat "$work/stopped.json.log"; }

# A server whose jobs are launched with mpirun: the same design as on the command line, and a
# cancel that reaches rank 0 through mpirun (SIGUSR1) and keeps the partial result.
"$studio" serve --port 0 --data "$work/server" --job-launch "mpirun -n 3 --oversubscribe" >"$work/serve.log" 2>&1 &
server=$!
port=""
for _ in $(seq 100); do
  port=$(sed -n 's|^studio serve: http://127.0.0.1:\([0-9]*\) .*|\1|p' "$work/serve.log")
  [ -n "$port" ] && break
  sleep 0.1
done
api="http://127.0.0.1:$port/api/v1"
job_field() { curl -s "$api/jobs/$1" | grep -o "\"$2\": *\"[a-z]*\"" | head -1 | sed 's/.*"\([a-z]*\)"$/\1/'; }
wait_job() {  # wait_job ID: until it has ended, 180 s at most
  for _ in $(seq 1800); do
    case "$(job_field "$1" status)" in finished | failed | cancelled | interrupted) return ;; esac
    sleep 0.1
  done
}
configs() { grep -o '"fsm_config": *"[^"]*"' "$1" | sed 's/": */":/'; }
if [ -n "$port" ]; then
  curl -s -X POST "$api/arenas" -d '{"preset": "aac"}' >/dev/null
  curl -s -X POST "$api/jobs" -d '{"method": "chocolate", "arena_id": 1, "budget": 240, "seed": 11, "length_s": 20}' >/dev/null
  wait_job 1
  [ "$(job_field 1 status)" = finished ] && pass || { fail "the mpirun job: $(curl -s "$api/jobs/1" | head -c 400)"; }
  curl -s "$api/jobs/1/result" >"$work/server-job.json"
  if [ -n "$(configs "$work/server-job.json")" ] && [ "$(configs "$work/server-job.json")" = "$(configs "$work/chocolate-pool.json")" ]; then
    pass
  else
    fail "the mpirun job's designs differ from the command line's"
  fi
  curl -s -X POST "$api/jobs" -d '{"method": "chocolate", "arena_id": 1, "budget": 20000, "seed": 2, "length_s": 10}' >/dev/null
  # Its first event comes about 3 s in when idle; up to 180 s here, as wait_job. grep reads whole
  # answers: under pipefail, `curl | grep -q` fails when grep quits before curl has written all.
  for _ in $(seq 1800); do grep -q '"event_count": *[1-9]' <<<"$(curl -s "$api/jobs/2")" && break; sleep 0.1; done
  curl -s -X POST "$api/jobs/2/cancel" -d '' >/dev/null
  wait_job 2
  [ "$(job_field 2 status)" = cancelled ] && pass || fail "the cancelled mpirun job is $(job_field 2 status)"
  grep -q '"stopped": *true' <<<"$(curl -s "$api/jobs/2/result")" && pass ||
    fail "the cancelled mpirun job has no partial result: job $(curl -s "$api/jobs/2" | head -c 600); result $(curl -s "$api/jobs/2/result" | head -c 300)"
else
  fail "the server did not start: $(cat "$work/serve.log")"
fi
kill "$server" 2>/dev/null
wait "$server" 2>/dev/null

echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
