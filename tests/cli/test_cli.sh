#!/usr/bin/env bash
# The command line as a user drives it: exit codes, messages, files written and not written.
# Usage: test_cli.sh STUDIO_BINARY SOURCE_DIR
set -uo pipefail
studio=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
passes=0

pass() { passes=$((passes + 1)); }
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
expect_code() {  # expect_code CODE DESCRIPTION -- command...
  local want=$1 what=$2; shift 3
  "$@" >"$work/out" 2>"$work/err"
  local got=$?
  if [ "$got" -eq "$want" ]; then pass; else fail "$what: exit $got, wanted $want"; cat "$work/out" "$work/err"; fi
}
expect_text() {  # expect_text FILE TEXT DESCRIPTION
  if grep -qF -- "$2" "$1"; then pass; else fail "$3: '$2' not in $(basename "$1")"; cat "$1"; fi
}

expect_code 0 "help" -- "$studio" --help
expect_text "$work/out" "validate" "help lists validate"
for cmd in validate import export presets; do
  expect_code 0 "$cmd --help" -- "$studio" "$cmd" --help
done
expect_code 0 "version" -- "$studio" --version
expect_code 2 "no subcommand" -- "$studio"
expect_code 2 "unknown option" -- "$studio" validate --bogus x

# presets
expect_code 0 "presets" -- "$studio" presets
expect_text "$work/out" "aac" "presets lists aac"
expect_text "$work/out" "lcn" "presets lists lcn"

# export AAC, import it back: the same JSON, byte for byte
aac="$src/assets/missions/aac.json"
expect_code 0 "export aac" -- "$studio" export "$aac" -o "$work/aac.argos"
[ "$(grep -c '<box id="wall_' "$work/aac.argos")" -eq 12 ] && pass || fail "aac.argos has 12 walls"
expect_text "$work/aac.argos" '<body position="-1.231,0,0" orientation="0,0,0"' "reference wall position"
expect_text "$work/aac.argos" '<e-puck id="epuck20">' "robot epuck20"
expect_code 0 "import aac" -- "$studio" import "$work/aac.argos" -o "$work/aac.json"
if cmp -s "$aac" "$work/aac.json"; then pass; else fail "import(export(aac.json)) differs"; diff "$aac" "$work/aac.json" | head; fi
expect_code 0 "validate json" -- "$studio" validate "$aac"
expect_text "$work/out" "valid" "validate says valid"
expect_code 0 "validate argos" -- "$studio" validate "$work/aac.argos"

# a foreign reference file imports
expect_code 0 "import reference" -- "$studio" import "$src/tests/data/argos/reference_sca.argos" -o "$work/sca.json"
expect_code 0 "validate imported" -- "$studio" validate "$work/sca.json"

# bad input: clear errors, non-zero exits, and the existing output file is left untouched
printf '{"format": "swarm-mission-studio/arena", "version": 1, "patches": [{"kind": "disk", "center": [0, 0], "diameter": -1, "color": "black"}]}' >"$work/bad.json"
expect_code 1 "validate bad" -- "$studio" validate "$work/bad.json"
expect_text "$work/err" "/patches/0/diameter" "validation names the path"
echo "keep me" >"$work/out.argos"
expect_code 1 "export bad" -- "$studio" export "$work/bad.json" -o "$work/out.argos"
expect_text "$work/out.argos" "keep me" "a refused export leaves the old file"
expect_code 0 "export --force" -- "$studio" export "$work/bad.json" -o "$work/forced.argos" --force
expect_code 1 "bad fsm-config" -- "$studio" export "$aac" -o "$work/x.argos" --fsm-config "--nstates 1 --s0 9"
expect_text "$work/err" "token 4 '9'" "fsm-config error names the token"
expect_code 1 "malformed argos" -- "$studio" import "$src/tests/data/argos/bad_values.argos" -o "$work/never.json"
expect_text "$work/err" "bad_values.argos:7:" "import error gives the line"
[ ! -e "$work/never.json" ] && pass || fail "a failed import writes no file"
expect_code 3 "missing file" -- "$studio" validate "$work/does-not-exist.json"
expect_text "$work/err" "no such file" "missing file message"
expect_code 3 "unwritable output" -- "$studio" export "$aac" -o "$work/no/such/dir/x.argos"
sed 's/"length_s": [0-9.]*/"length_s": 1e400/' "$aac" >"$work/huge.json"
grep -q '1e400' "$work/huge.json" || fail "the test arena has no length_s to make huge"
expect_code 1 "a number too large for a double" -- "$studio" validate "$work/huge.json"
expect_text "$work/err" "/mission/length_s" "the number's field is named"
printf 'not json at all' >"$work/garbage.json"
expect_code 1 "garbage" -- "$studio" validate "$work/garbage.json"
expect_text "$work/err" "not valid JSON" "garbage message"

# presets --write regenerates the committed assets exactly
expect_code 0 "presets --write" -- "$studio" presets --write "$work/presets"
if diff -r "$src/assets/missions" "$work/presets" >/dev/null; then pass; else fail "assets/missions is stale"; fi

# simulate: the reference's "Score X" on the last line, overrides, several seeds, trace, JSON
stop_on_black="--nstates 2 --s0 0 --rwm0 50 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1"
expect_code 0 "simulate" -- "$studio" simulate "$aac" --fsm-config "$stop_on_black" --seed 1
if tail -n 1 "$work/out" | grep -Eq '^Score [0-9]+$'; then pass; else fail "simulate prints Score X last"; cat "$work/out"; fi
cp "$work/out" "$work/first"
expect_code 0 "simulate again" -- "$studio" simulate "$aac" --fsm-config "$stop_on_black" --seed 1
if cmp -s "$work/out" "$work/first"; then pass; else fail "the same seed gives the same score"; fi
# irace's AutoMoDe target runner passes the controller as separate words, last
expect_code 0 "simulate, quoted controller" -- "$studio" simulate "$aac" --seed 2 --length 10 --fsm-config "$stop_on_black"
cp "$work/out" "$work/quoted"
# shellcheck disable=SC2086
expect_code 0 "simulate, controller as words" -- "$studio" simulate "$aac" --seed 2 --length 10 --fsm-config $stop_on_black
if cmp -s "$work/out" "$work/quoted"; then pass; else fail "the controller as words runs the same"; fi
expect_code 0 "simulate --runs" -- "$studio" simulate "$aac" --fsm-config "$stop_on_black" --seed 1 --runs 3 --length 30 --robots 10
[ "$(grep -c '^Score ' "$work/out")" -eq 3 ] && pass || fail "one Score line per seed"
expect_text "$work/out" "Mean " "mean and SD after the runs"
expect_code 0 "simulate --trace --json" -- "$studio" simulate "$aac" --fsm-config "$stop_on_black" --length 2 --trace "$work/trace.json" --json
expect_text "$work/trace.json" '"swarm-mission-studio/trace"' "trace format"
expect_text "$work/out" '"summary"' "JSON summary"
expect_code 0 "simulate evostick" -- "$studio" simulate "$aac" --length 5 --weights "$(printf '0.5 %.0s' $(seq 50))"
expect_code 1 "simulate bad fsm" -- "$studio" simulate "$aac" --fsm-config "--nstates 1 --s0 0"
expect_text "$work/err" "--rwm0" "bad fsm-config names what is missing"
expect_code 1 "simulate no controller" -- "$studio" simulate "$aac"
expect_code 1 "simulate bad weights" -- "$studio" simulate "$aac" --weights "1 2 3"
expect_code 1 "simulate unknown objective" -- "$studio" simulate "$aac" --fsm-config "$stop_on_black" --objective Nope
expect_text "$work/err" "unknown objective 'Nope'" "unknown objective message"
expect_code 1 "simulate objective without its patch" -- "$studio" simulate "$src/assets/missions/lcn.json" --fsm-config "$stop_on_black" --objective AAC
expect_code 1 "simulate too many robots" -- "$studio" simulate "$src/assets/missions/homing.json" --fsm-config "$stop_on_black" --robots 900
expect_text "$work/err" "spawn areas can hold about" "an arena too small for the robots is refused"
expect_code 2 "simulate bad runs" -- "$studio" simulate "$aac" --fsm-config "$stop_on_black" --runs 0
expect_code 1 "simulate an invalid arena" -- "$studio" simulate "$work/bad.json" --fsm-config "$stop_on_black"
expect_text "$work/err" "/patches/0/diameter" "simulate lists the arena's problems"
expect_code 1 "simulate bad arena" -- "$studio" simulate "$work/garbage.json" --fsm-config "$stop_on_black"

# design: a small Objective-Cho and Objective-Evo, a result file, bad input, Ctrl-C
expect_code 0 "design chocolate" -- "$studio" design "$aac" --method chocolate --budget 120 --length 5 --seed 2 -o "$work/design.json"
expect_text "$work/design.json" '"swarm-mission-studio/design"' "design result format"
expect_text "$work/design.json" '"fsm_config"' "design result has the controller"
expect_text "$work/err" "iteration 1:" "plain progress lines when not a terminal"
best=$(sed -n 's/^fsm-config: //p' "$work/out")
expect_code 0 "the designed controller simulates" -- "$studio" simulate "$aac" --length 5 --fsm-config "$best"
expect_text "$work/design.json" '"test_type": "F-test"' "a design races with irace's F-test by default"
expect_code 0 "design with a t-test race" -- "$studio" design "$aac" --method chocolate --budget 120 --length 5 --seed 2 --test-type t-test-holm -o "$work/design-t.json"
expect_text "$work/design-t.json" '"test_type": "t-test-holm"' "the result names the race's test"
expect_code 2 "design with an unknown race test" -- "$studio" design "$aac" --test-type friedman -o "$work/x.json"
expect_code 0 "design evostick" -- "$studio" design "$aac" --method evostick --budget 60 --length 5 -o "$work/evo.json"
expect_text "$work/evo.json" '"weights"' "evostick result has weights"
# --evaluate: the held-out score is the one studio simulate gives on the same seeds
expect_code 0 "design --evaluate" -- "$studio" design "$aac" --budget 120 --length 5 --seed 3 --evaluate 4 --evaluate-seed 500 -o "$work/held.json"
expect_text "$work/out" "over 4 runs, seeds 500..503" "the held-out score names its seeds"
held=$(sed -n 's/^held-out score \([^ ]*\) (sd \([^)]*\)).*/Mean \1 SD \2/p' "$work/out")
best=$(sed -n 's/^fsm-config: //p' "$work/out")
"$studio" simulate "$aac" --length 5 --fsm-config "$best" --runs 4 --seed 500 >"$work/sim" 2>&1
[ -n "$held" ] && [ "$(tail -1 "$work/sim")" = "$held" ] && pass || fail "held-out '$held' is not simulate's '$(tail -1 "$work/sim")'"
expect_text "$work/held.json" '"first_seed": 500' "the result records the held-out seeds"
python3 - "$work/held.json" "$(tail -1 "$work/sim")" <<'PY' && pass || fail "the result's held-out mean is simulate's"
import json, sys
held = json.load(open(sys.argv[1]))["held_out"]
assert held["runs"] == 4, held
assert f"{held['mean']:.2f}".rstrip("0").rstrip(".") == sys.argv[2].split()[1], (held, sys.argv[2])
PY
python3 -c "import json, sys; sys.exit('held_out' in json.load(open(sys.argv[1])))" "$work/design.json" && pass || fail "no held_out without --evaluate"
expect_code 2 "--evaluate seeds past the last one" -- "$studio" design "$aac" --evaluate 10 --evaluate-seed 18446744073709551610 -o "$work/z.json"
expect_text "$work/err" "leaves no room for 10 consecutive seeds" "--evaluate-seed too large says why"
python3 -c "import json; a = json.load(open('$aac')); a['mission']['objective'] = ''; json.dump(a, open('$work/no-objective.json', 'w'))"
expect_code 1 "demo-cho --evaluate without an objective" -- "$studio" design "$work/no-objective.json" --method demo-cho --iterations 1 --budget 60 --length 5 --evaluate 2 -o "$work/z.json"
expect_text "$work/err" "--evaluate scores the design on it" "--evaluate without an objective says why"
[ ! -e "$work/z.json" ] && pass || fail "a refused --evaluate writes no file"
expect_code 2 "design unknown method" -- "$studio" design "$aac" --method annealing -o "$work/x.json"
expect_code 1 "design with an unknown objective" -- "$studio" design "$aac" --objective Nope --budget 100 -o "$work/x.json"
[ ! -e "$work/x.json" ] && pass || fail "a refused design writes no file"
"$studio" design "$aac" --budget 100000 --length 60 -o "$work/stopped.json" >"$work/out" 2>"$work/err" &
pid=$!
sleep 3
kill -INT "$pid"
wait "$pid"
code=$?
[ "$code" -eq 130 ] && pass || { fail "Ctrl-C ends a design with 130, not $code"; cat "$work/err"; }
expect_text "$work/stopped.json" '"stopped": true' "a stopped design leaves a valid partial result"

expect_code 0 "design demo-cho" -- "$studio" design "$aac" --method demo-cho --iterations 2 --budget 100 --length 5 -o "$work/demo.json"
expect_text "$work/demo.json" '"t_curve"' "demo-cho writes its t-curve"
expect_text "$work/err" "iteration 2: t = " "demo-cho reports every iteration"
expect_text "$work/out" " after 2 iterations, " "demo-cho's summary counts its iterations (not PFSM_0)"
if grep -q $'\r' "$work/err"; then fail "no terminal control characters in a log"; else pass; fi
# A demo-cho design killed outright (no time to write a partial result) goes on from the file
# it keeps up to date, to the uninterrupted design; a finished one is extended the same way.
demo=(design "$aac" --method demo-cho --budget 600 --length 20 --seed 3 --threads 1)
expect_code 0 "demo-cho run through" -- "$studio" "${demo[@]}" --iterations 3 -o "$work/demo-whole.json"
: >"$work/demo-killed.err"
"$studio" "${demo[@]}" --iterations 3 -o "$work/demo-killed.json" >/dev/null 2>"$work/demo-killed.err" &
pid=$!
for _ in $(seq 600); do grep -q "iteration 1: t" "$work/demo-killed.err" && break; sleep 0.1; done
kill -KILL "$pid"
wait "$pid" 2>/dev/null
expect_text "$work/demo-killed.json" '"stopped": true' "a running demo-cho design keeps its result so far in -o"
python3 -c "import json, sys; sys.exit(len(json.load(open(sys.argv[1]))['t_curve']) >= 4)" "$work/demo-killed.json" && pass ||
  fail "the kill came after the design's end, so resuming it shows nothing"
expect_code 0 "demo-cho --resume after a kill" -- "$studio" "${demo[@]}" --iterations 3 --resume "$work/demo-killed.json" -o "$work/demo-killed.json"
expect_text "$work/err" "resuming $work/demo-killed.json after iteration" "resume says where it goes on"
expect_code 0 "demo-cho of fewer iterations" -- "$studio" "${demo[@]}" --iterations 1 -o "$work/demo-short.json"
expect_code 0 "demo-cho extended by --resume" -- "$studio" "${demo[@]}" --iterations 3 --resume "$work/demo-short.json" -o "$work/demo-extended.json"
for f in demo-killed demo-extended; do
  python3 - "$work/demo-whole.json" "$work/$f.json" <<'PY' && pass || fail "the $f design is not the uninterrupted one"
import json, sys
whole, other = (json.load(open(p)) for p in sys.argv[1:])
strip = lambda d: [{k: v for k, v in e.items() if k != "runs_used"} for e in d["t_curve"]]
assert len(whole["t_curve"]) == 4 and not other["stopped"], other["stopped"]
assert strip(whole) == strip(other) and whole["best"] == other["best"], (strip(whole), strip(other))
PY
done
# The incremental protocol resumes from its run cache beside the result; without it, it cannot.
[ -s "$work/demo-killed.runs" ] && pass || fail "an incremental design keeps its run cache beside its result"
cp "$work/demo-short.json" "$work/demo-lost.json"
expect_code 1 "demo-cho --resume without its run cache" -- "$studio" "${demo[@]}" --iterations 3 --resume "$work/demo-lost.json" -o "$work/z.json"
expect_text "$work/err" "demo-lost.runs" "a resume without its run cache names the file it needs"
expect_code 0 "demo-cho --resume with --cache naming the file" -- "$studio" "${demo[@]}" --iterations 3 --resume "$work/demo-lost.json" --cache "$work/demo-short.runs" -o "$work/demo-found.json"
# With the cache off every run is simulated: the same design, only slower.
expect_code 0 "demo-cho --no-cache" -- "$studio" "${demo[@]}" --iterations 3 --no-cache -o "$work/demo-uncached.json"
python3 - "$work/demo-whole.json" "$work/demo-uncached.json" "$work/demo-found.json" <<'PY' && pass || fail "--no-cache or a resume from --cache changed the design"
import json, sys
whole, *others = (json.load(open(p)) for p in sys.argv[1:])
for other in others:
    assert whole["t_curve"] == other["t_curve"] or all(
        {k: v for k, v in a.items() if k != "runs_used"} == {k: v for k, v in b.items() if k != "runs_used"}
        for a, b in zip(whole["t_curve"], other["t_curve"])), "t_curve"
    assert whole["best"] == other["best"] and whole["cache_hits"] == other["cache_hits"]
assert whole["protocol"] == "incremental" and whole["cache_hits"] > 0, whole["cache_hits"]
PY
# A sequence (demonstrations at moments) resumes from its run cache, which keeps the swarm at
# the moments' ticks, to the uninterrupted design.
# Shift in 20 s, its windows 0 - 10 and 10 - 20 s: the same sequence in a sixth of the simulation.
python3 - "$src/assets/missions/shift.json" "$work/shift-20.json" <<'PY'
import json, sys
arena = json.load(open(sys.argv[1]))
arena["mission"]["length_s"] = 20
for d in arena["demonstrations"]:
    d["moment"] = {"from_s": 0, "to_s": 10} if d["moment"]["from_s"] == 0 else {"from_s": 10, "to_s": 20}
json.dump(arena, open(sys.argv[2], "w"))
PY
shift=(design "$work/shift-20.json" --method demo-cho --budget 300 --seed 2 --threads 1)
# A shorter run than the moments: simulate scores the controller all the same (no moment changes
# a score), a design is refused at the moment it could not see.
expect_code 0 "simulate a sequence's arena for 0.1 s" -- "$studio" simulate "$src/assets/missions/shift.json" --fsm-config "--nstates 1 --s0 0 --rwm0 5" --length 0.1
expect_code 1 "design a sequence in a run shorter than its moments" -- "$studio" "${shift[@]}" --iterations 1 --length 15 -o "$work/z.json"
expect_text "$work/err" "/demonstrations/2/moment: the window 10 - 20 s is outside the run, which lasts 15 s" "a design names the moment outside its run"
expect_code 0 "Shift's sequence designed" -- "$studio" "${shift[@]}" --iterations 2 -o "$work/shift-whole.json"
expect_code 0 "Shift's sequence, one iteration" -- "$studio" "${shift[@]}" --iterations 1 -o "$work/shift-short.json"
expect_code 0 "Shift's sequence extended by --resume" -- "$studio" "${shift[@]}" --iterations 2 --resume "$work/shift-short.json" -o "$work/shift-extended.json"
[ "$(head -c 8 "$work/shift-short.runs")" = SMSRUNS5 ] && pass || fail "a sequence's run cache is version 5"
python3 - "$work/shift-whole.json" "$work/shift-extended.json" <<'PY' && pass || fail "the resumed sequence is not the uninterrupted one"
import json, sys
whole, other = (json.load(open(p)) for p in sys.argv[1:])
strip = lambda d: [{k: v for k, v in e.items() if k != "runs_used"} for e in d["t_curve"]]
assert strip(whole) == strip(other) and whole["best"] == other["best"], (strip(whole), strip(other))
assert len(whole["t_curve"][0]["features"]) == 2 * 20 * 3, len(whole["t_curve"][0]["features"])  # two moments x robots x (two patches, neighbours)
PY
# The thesis's loop, and its resume, are still there.
expect_code 0 "demo-cho --protocol thesis" -- "$studio" "${demo[@]}" --iterations 2 --protocol thesis -o "$work/demo-thesis.json"
expect_text "$work/demo-thesis.json" '"protocol": "thesis"' "the thesis protocol is recorded"
[ ! -e "$work/demo-thesis.runs" ] && pass || fail "the thesis's loop keeps no run cache"
expect_code 1 "resume a thesis design as an incremental one" -- "$studio" "${demo[@]}" --iterations 3 --resume "$work/demo-thesis.json" -o "$work/z.json"
expect_text "$work/err" "it was run with --protocol thesis, not incremental" "resume names the protocol that differs"
expect_code 0 "resume a thesis design" -- "$studio" "${demo[@]}" --iterations 3 --protocol thesis --resume "$work/demo-thesis.json" -o "$work/demo-thesis.json"
expect_code 1 "demo-cho --resume with another budget" -- "$studio" design "$aac" --method demo-cho --budget 500 --length 20 --seed 3 --iterations 3 --resume "$work/demo-whole.json" -o "$work/z.json"
expect_text "$work/err" "cannot resume the design in $work/demo-whole.json: it was run with --budget 600, not 500" "resume names the setting that differs"
expect_code 1 "resume with features at the end" -- "$studio" "${demo[@]}" --iterations 3 --features-over end --resume "$work/demo-whole.json" -o "$work/z.json"
expect_text "$work/err" "it was run with --features-over run, not end" "resume names --features-over"
expect_code 2 "an unknown --features-over" -- "$studio" design "$aac" --method demo-cho --features-over final -o "$work/z.json"
expect_code 0 "demo-cho with features over the run" -- "$studio" design "$aac" --method demo-cho --features-over run --iterations 1 --budget 100 --length 5 -o "$work/over.json"
expect_text "$work/over.json" '"features_over": "run"' "the result says when its features were taken"
expect_text "$work/demo-whole.json" '"features_over": "run"' "the incremental protocol's features are over the run by default"
expect_text "$work/demo-thesis.json" '"features_over": "end"' "the thesis protocol's are at the end by default"
homing="$src/assets/missions/homing.json"
expect_code 0 "demo-cho on demonstrations that hold at the end" -- "$studio" design "$homing" --method demo-cho --iterations 1 --budget 100 --length 5 -o "$work/homing.json"
expect_text "$work/homing.json" '"features_over": "late"' "the incremental protocol's features are over the run's second half when the demonstrations hold at the end"
expect_code 0 "experiment on demonstrations that hold at the end" -- "$studio" experiment homing --methods demo-cho --designs 1 --iterations 1 --budget 80 --length 5 -o "$work/homing-experiment"
grep -A3 '"features_over"' "$work/homing-experiment/experiment.json" | tr -d ' \n' | grep -q '"features_over":{"demo-cho":"late","demo-cho-thesis":"end"}' && pass ||
  fail "an experiment's incremental timing follows the mission's demonstrations"
[ "$(head -c 8 "$work/over.runs")" = SMSRUNS5 ] && pass || fail "a design with features over the run writes its cache in version 5"
expect_code 0 "demo-cho with features over the run's second half" -- "$studio" design "$aac" --method demo-cho --features-over late --iterations 1 --budget 100 --length 5 -o "$work/late.json"
expect_text "$work/late.json" '"features_over": "late"' "the result says its features were over the run's second half"
expect_code 1 "resume a late design over the whole run" -- "$studio" design "$aac" --method demo-cho --features-over run --iterations 2 --budget 100 --length 5 --resume "$work/late.json" -o "$work/z.json"
expect_text "$work/err" "it was run with --features-over late, not run" "resume names the second half"
expect_code 1 "demo-cho --resume with fewer iterations" -- "$studio" "${demo[@]}" --iterations 2 --resume "$work/demo-whole.json" -o "$work/z.json"
expect_text "$work/err" "give --iterations 3 or more" "resume says how many iterations it needs"
expect_code 2 "chocolate --resume" -- "$studio" design "$aac" --budget 100 --resume "$work/demo-whole.json" -o "$work/z.json"
expect_code 1 "--resume of something else" -- "$studio" "${demo[@]}" --resume "$aac" -o "$work/z.json"
expect_text "$work/err" "not a Demonstration-Cho design" "--resume says what the file is not"
[ ! -e "$work/z.json" ] && pass || fail "a refused --resume writes no file"
expect_code 1 "demo-cho without demonstrations" -- "$studio" design "$src/assets/missions/sca.json" --method demo-cho --budget 100 -o "$work/y.json"
expect_text "$work/err" "no demonstration" "demo-cho without demonstrations says why"
[ ! -e "$work/y.json" ] && pass || fail "a refused demo-cho writes no file"
expect_code 0 "experiment" -- "$studio" experiment aac --designs 2 --iterations 1 --budget 80 --length 5 -o "$work/experiment"
[ "$(grep -c '^demo-cho,' "$work/experiment/scores.csv")" -eq 2 ] && pass || fail "two demo-cho designs in scores.csv"
[ "$(grep -c '^evostick,' "$work/experiment/scores.csv")" -eq 2 ] && pass || fail "two evostick designs in scores.csv"
expect_text "$work/experiment/t_curves.csv" "method,design,iteration,t,best_t,simulations" "t-curves header"
[ "$(grep -c '^demo-cho-thesis,' "$work/experiment/scores.csv")" -eq 2 ] && pass || fail "two demo-cho-thesis designs in scores.csv"
expect_text "$work/experiment/timings.csv" "method,design,seconds" "an experiment keeps each design's wall time"
expect_text "$work/experiment/experiment.json" '"swarm-mission-studio/experiment"' "experiment JSON"
expect_text "$work/experiment/summary.csv" "method,designs,median,notch_low,notch_high" "summary.csv header"
[ "$(grep -c '^chocolate,2,' "$work/experiment/summary.csv")" -eq 1 ] && pass || fail "summary.csv has a row per method"
expect_code 0 "summary" -- "$studio" summary "$work/experiment"
expect_text "$work/out" "8 of 8 designs" "summary says how many designs"
expect_text "$work/out" "notch" "summary has the notch column"
[ "$(grep -cE '^(demo-cho|demo-cho-thesis|chocolate|evostick) +2 ' "$work/out")" -eq 4 ] && pass || fail "summary has a line per method"
expect_code 0 "experiment with a t-test race" -- "$studio" experiment aac --designs 1 --iterations 1 --budget 80 --length 5 --test-type t-test -o "$work/experiment-t"
expect_text "$work/experiment-t/experiment.json" '"test_type": "t-test"' "experiment.json records the race test"
expect_code 0 "summary of a t-test experiment" -- "$studio" summary "$work/experiment-t"
expect_text "$work/out" "irace's t-test race" "summary names a race test other than the F-test"
expect_code 0 "summary --csv" -- "$studio" summary "$work/experiment/experiment.json" --csv
cmp -s "$work/out" "$work/experiment/summary.csv" && pass || fail "summary --csv prints summary.csv"
unrescored=$(cat "$work/experiment/"*.csv "$work/experiment/experiment.json" | md5sum)
expect_code 1 "summary --rescore of an experiment with another run length" -- "$studio" summary "$work/experiment" --rescore 3
expect_text "$work/err" "give it with --arena (and --length if the experiment had one)" "rescore says how to name the arena"
expect_code 1 "summary --rescore on another arena" -- "$studio" summary "$work/experiment" --rescore 3 --arena sca --length 5
expect_text "$work/err" "is not the arena the experiment" "rescore refuses another arena"
expect_code 0 "summary --rescore" -- "$studio" summary "$work/experiment" --rescore 3 --arena aac --length 5 --threads 2
expect_text "$work/out" "scores: each design's mean over 3 runs, seeds 100000..100002, the same for every design" "rescore says which runs"
[ "$(grep -cE '^(demo-cho|demo-cho-thesis|chocolate|evostick) [12]: .* \(the experiment.s ' "$work/out")" -eq 8 ] && pass || fail "rescore lists every design"
rescored=$(sed -n 's/^chocolate 1: \([^ ]*\) .*/\1/p' "$work/out")
fsm=$(sed -n 's/^chocolate,1,[0-9]*,[^,]*,"\(.*\)"$/\1/p' "$work/experiment/scores.csv")
simulated=$("$studio" simulate "$aac" --fsm-config "$fsm" --seed 100000 --runs 3 --length 5 | sed -n 's/^Mean \([^ ]*\) .*/\1/p')
awk -v a="$rescored" -v b="$simulated" 'BEGIN { d = a - b; exit !(a != "" && d < 0.006 && d > -0.006) }' && pass || fail "a rescored design scores what studio simulate gives on those runs ($rescored, $simulated)"
expect_code 2 "summary --arena without --rescore" -- "$studio" summary "$work/experiment" --arena aac
expect_code 0 "summary --rescore --csv" -- "$studio" summary "$work/experiment" --rescore 3 --arena aac --length 5 --csv
expect_text "$work/out" "method,designs,median,notch_low" "rescore --csv prints the summary's columns"
[ "$(cat "$work/experiment/"*.csv "$work/experiment/experiment.json" | md5sum)" = "$unrescored" ] && pass || fail "rescore leaves the experiment's files as they were"
expect_code 3 "summary of a missing experiment" -- "$studio" summary "$work/nowhere"
expect_code 1 "summary of something else" -- "$studio" summary "$work/demo.json"
expect_text "$work/err" "not an experiment" "summary says what the file is not"
expect_code 1 "an experiment never overwrites another" -- "$studio" experiment aac --designs 2 --iterations 1 --budget 80 --length 5 -o "$work/experiment"
expect_text "$work/err" "already holds an experiment (8 designs); --resume" "an existing experiment is named, with --resume"
expect_code 0 "resume a finished experiment" -- "$studio" experiment aac --designs 2 --iterations 1 --budget 80 --length 5 --resume -o "$work/experiment"
expect_text "$work/err" "resuming" "resume says what it found"
expect_code 1 "resume with another budget" -- "$studio" experiment aac --designs 2 --iterations 1 --budget 100 --length 5 --resume -o "$work/experiment"
expect_text "$work/err" "it was run with --budget 80, not 100" "resume names the setting that differs"
expect_code 1 "resume with another race test" -- "$studio" experiment aac --designs 2 --iterations 1 --budget 80 --length 5 --test-type t-test --resume -o "$work/experiment"
expect_text "$work/err" "it was run with --test-type F-test, not t-test" "resume names the race test that differs"
expect_code 1 "resume with another run length" -- "$studio" experiment aac --designs 2 --iterations 1 --budget 80 --length 6 --resume -o "$work/experiment"
expect_text "$work/err" "another arena or run length" "resume refuses another arena"
grep -A3 '"features_over"' "$work/experiment/experiment.json" | tr -d ' \n' | grep -q '"features_over":{"demo-cho":"run","demo-cho-thesis":"end"}' && pass ||
  fail "experiment.json records each protocol's default timing"
expect_code 1 "resume with one timing for both" -- "$studio" experiment aac --designs 2 --iterations 1 --budget 80 --length 5 --features-over end --resume -o "$work/experiment"
expect_text "$work/err" "it was run with --features-over run, not end" "resume names the timing that differs"
# Some methods alone: their designs are the full experiment's; --resume may add methods, not drop them.
expect_code 0 "experiment of one method" -- "$studio" experiment aac --methods evostick --designs 2 --iterations 1 --budget 80 --length 5 -o "$work/experiment-evo"
[ "$(grep -c '^evostick,' "$work/experiment-evo/scores.csv")" -eq 2 ] && [ "$(grep -vc '^evostick,' "$work/experiment-evo/scores.csv")" -eq 1 ] && pass ||
  fail "an experiment of evostick alone has its two designs and nothing else"
[ "$(grep '^evostick,' "$work/experiment-evo/scores.csv")" = "$(grep '^evostick,' "$work/experiment/scores.csv")" ] && pass ||
  fail "a method run alone gives the full experiment's designs of it"
expect_code 0 "resume adding a method" -- "$studio" experiment aac --methods evostick,chocolate --designs 2 --iterations 1 --budget 80 --length 5 --resume -o "$work/experiment-evo"
[ "$(grep -c '^chocolate,' "$work/experiment-evo/scores.csv")" -eq 2 ] && pass || fail "a resume that adds a method runs its designs"
expect_code 1 "resume dropping a method" -- "$studio" experiment aac --methods chocolate --designs 2 --iterations 1 --budget 80 --length 5 --resume -o "$work/experiment-evo"
expect_text "$work/err" "it holds evostick designs, which --methods chocolate would drop" "resume names the method it would drop"
expect_code 2 "an unknown method" -- "$studio" experiment aac --methods annealing --designs 1 -o "$work/experiment-none"
expect_code 1 "a method given twice" -- "$studio" experiment aac --methods chocolate,chocolate --designs 1 -o "$work/experiment-none"
expect_text "$work/err" "--methods: 'chocolate' is given twice" "a repeated method is named"
# Ctrl-C after the first design, then --resume: the same files as an uninterrupted run.
exp=(experiment aac --designs 2 --iterations 2 --budget 300 --length 20 --seed 5 --threads 1)
expect_code 0 "experiment run through" -- "$studio" "${exp[@]}" -o "$work/through"
# A log of its own, created empty first: $work/err still holds the run above's "1/8:" line, and
# the background command truncates it only once it starts, so the wait could end at once and
# the interrupt arrive while the shell still ignores SIGINT for the job (not yet our handler).
: >"$work/broken.err"
"$studio" "${exp[@]}" -o "$work/broken" >"$work/out" 2>"$work/broken.err" &
pid=$!
for _ in $(seq 600); do grep -q "^1/8:" "$work/broken.err" && break; sleep 0.1; done
kill -INT "$pid"
wait "$pid"
code=$?
[ "$code" -eq 130 ] && pass || { fail "Ctrl-C ends an experiment with 130, not $code"; cat "$work/broken.err"; }
expect_text "$work/broken.err" "the same command with --resume runs the rest" "a stopped experiment says how to go on"
expect_text "$work/broken/experiment.json" '"stopped": true' "a stopped experiment keeps its designs"
expect_code 0 "resume the stopped experiment" -- "$studio" "${exp[@]}" --resume -o "$work/broken"
for f in scores.csv t_curves.csv experiment.json; do
  cmp -s "$work/through/$f" "$work/broken/$f" && pass || fail "a resumed experiment's $f differs from an uninterrupted run's"
done
# Killed outright in the middle of its first Demonstration-Cho design: experiment.json keeps
# that design's iterations, and --resume goes on from them to the same files.
in_progress() {  # in_progress DIR: the iterations experiment.json holds of a design in progress
  python3 -c "import json, sys; print(len((json.load(open(sys.argv[1])).get('in_progress') or {}).get('t_curve', [])))" "$1/experiment.json" 2>/dev/null || echo 0
}
"$studio" "${exp[@]}" -o "$work/killed" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 600); do [ "$(in_progress "$work/killed")" -ge 2 ] && break; sleep 0.1; done
kill -KILL "$pid"
wait "$pid" 2>/dev/null
[ "$(in_progress "$work/killed")" -ge 2 ] && pass || fail "a killed experiment kept no iterations of the design in progress"
expect_code 1 "summary of an experiment in its first design" -- "$studio" summary "$work/killed"
expect_text "$work/err" "no designs yet; Demonstration-Cho design 1 (demo-cho) is at its iteration" "summary names the design in progress"
expect_code 0 "resume the killed experiment" -- "$studio" "${exp[@]}" --resume -o "$work/killed"
expect_text "$work/err" "and Demonstration-Cho design 1 (demo-cho) after its iteration" "resume names the design in progress"
for f in scores.csv t_curves.csv experiment.json; do
  cmp -s "$work/through/$f" "$work/killed/$f" && pass || fail "an experiment resumed in a design's middle: its $f differs from an uninterrupted run's"
done
printf '{"format": "swarm-mission-studio/experiment", "arena": 3}' >"$work/broken/experiment.json"
expect_code 1 "resume from a damaged experiment.json" -- "$studio" "${exp[@]}" --resume -o "$work/broken"
expect_text "$work/err" "experiment.json: /arena: expected a string" "a damaged experiment.json is named, with where"
expect_code 1 "experiment without demonstrations" -- "$studio" experiment sca --designs 1 --budget 60 -o "$work/experiment2"
expect_text "$work/err" "no demonstration" "experiment without demonstrations says why"
[ ! -e "$work/experiment2" ] && pass || fail "a refused experiment creates no directory"
expect_code 1 "experiment of an unknown mission" -- "$studio" experiment nowhere --designs 1 -o "$work/experiment3"
expect_text "$work/err" "neither a preset" "unknown mission message"
expect_code 0 "irace-parameters" -- "$studio" irace-parameters
if cmp -s "$work/out" "$src/tests/irace/parameters-chocolate.txt"; then pass; else fail "irace-parameters matches tests/irace"; fi

# calibrate: a malformed table is refused with its line
printf 'mission\tcontroller\n' >"$work/table.tsv"
expect_code 1 "calibrate bad table" -- "$studio" calibrate "$work/table.tsv"
expect_text "$work/err" "line 1" "calibration table error line"
# calibrate --tracks: four of the reference's SCA runs against four of ours, drawn and written
zcat "$src/tests/data/calibration/argos-tracks.tsv.gz" | awk -F'\t' 'NR == 1 || ($1 == "SCA" && $2 == "e" && $3 <= 4)' >"$work/tracks.tsv"
"$studio" calibrate --tracks "$work/tracks.tsv" --plot "$work/tracks.png" --write-tracks "$work/ours.tsv.gz" >"$work/out" 2>"$work/err"
[ $? -le 1 ] && pass || { fail "calibrate --tracks on four runs"; cat "$work/err"; }
expect_text "$work/out" "SCA	e	stay in the shelter once entered (s)" "calibrate --tracks prints the stays"
is_png() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]; }
is_png "$work/tracks.png" && pass || fail "calibrate --tracks --plot writes a PNG"
[ "$(zcat "$work/ours.tsv.gz" | head -1)" = "$(head -1 "$work/tracks.tsv")" ] && [ "$(zcat "$work/ours.tsv.gz" | wc -l)" -eq 9681 ] && pass ||
  fail "--write-tracks writes four runs of 121 seconds x 20 robots in the reference's format"
awk 'NR != 9' "$work/tracks.tsv" >"$work/holed.tsv"
expect_code 1 "calibrate a track table with a robot missing" -- "$studio" calibrate --tracks "$work/holed.tsv"
expect_text "$work/err" "line 9: robot 9 at t_s 0 is out of order" "a track table's missing robot is named by its line"
expect_code 2 "calibrate without a table" -- "$studio" calibrate
expect_code 2 "calibrate --plot without --tracks" -- "$studio" calibrate --poses "$src/tests/data/calibration/argos-poses.tsv" --plot "$work/x.png"

# assess: a controller in the design model and in pseudo-realities
expect_code 0 "assess explore-stop-on-black" -- "$studio" assess "$aac" --fsm-config "--nstates 2 --s0 0 --rwm0 50 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1" --realities 3 --runs 3 --length 20 --plot "$work/assess.png"
expect_text "$work/out" "design model: 3 runs (seeds 1 - 3)" "assess names the design model's runs"
expect_text "$work/out" "pseudo-realities: 3 x 3 runs, the same seeds" "assess names the pseudo-realities' runs"
expect_text "$work/out" "drop: " "assess prints the drop"
is_png "$work/assess.png" && pass || fail "assess --plot writes a PNG"
expect_code 0 "assess --json" -- "$studio" assess "$aac" --fsm-config "--nstates 1 --s0 0 --rwm0 50" --realities 2 --runs 2 --length 5 --json
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert len(d["pseudo_realities"]) == 2 and len(d["design_model"]["scores"]) == 2 and "rab_loss" in d["pseudo_realities"][0]["parameters"]' "$work/out" && pass ||
  fail "assess --json gives every score and every pseudo-reality's parameters"
printf '{"format": "swarm-mission-studio/reality-model", "version": 1, "parameters": {"rab_loss": {"low": 0.9, "high": 0.8}}}' >"$work/model.json"
expect_code 1 "assess with a model whose range ends before it starts" -- "$studio" assess "$aac" --fsm-config "--nstates 1 --s0 1" --model "$work/model.json"
expect_text "$work/err" "model.json: /parameters/rab_loss: the range 0.9 - 0.8 ends before it starts" "a bad reality model is named by file and field"
expect_code 1 "assess without a controller" -- "$studio" assess "$aac"

# robust design: every run in a pseudo-reality; held-out scores in the design model
expect_code 0 "design --robust" -- "$studio" design "$aac" --method chocolate --budget 60 --length 5 --seed 2 --robust --evaluate 3 -o "$work/robust.json"
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if len(d['robust']['reality_digest']) == 16 and 'parameters' in d['robust']['reality_model'] and d['held_out']['runs'] == 3 else 1)" "$work/robust.json" && pass ||
  fail "a robust result names the reality model it drew from"
expect_code 0 "the same design, plain" -- "$studio" design "$aac" --method chocolate --budget 60 --length 5 --seed 2 -o "$work/plain.json"
python3 -c "import json,sys; a,b=(json.load(open(p)) for p in sys.argv[1:3]); sys.exit(0 if 'robust' not in b and a['history'] != b['history'] else 1)" "$work/robust.json" "$work/plain.json" && pass ||
  fail "a plain design of the same seed races other runs, and has no robust"
expect_code 2 "--reality-model without --robust" -- "$studio" design "$aac" --method chocolate --budget 60 --reality-model "$src/assets/reality/e-puck.json" -o "$work/x.json"
expect_code 0 "demo-cho --robust" -- "$studio" design "$aac" --method demo-cho --iterations 1 --budget 120 --length 5 --seed 2 --robust -o "$work/robust-demo.json"
expect_text "$work/robust-demo.runs" "SMSRUNS6" "a robust design's run cache is of version 6"
expect_code 1 "resume a robust design without --robust" -- "$studio" design --resume "$work/robust-demo.json" --method demo-cho --iterations 2 --budget 120 --length 5 --seed 2 -o "$work/robust-demo.json"
expect_text "$work/err" "it was designed with --robust" "resume names the missing --robust"
expect_code 1 "design --robust with a model that does not read" -- "$studio" design "$aac" --method chocolate --budget 60 --robust --reality-model "$work/model.json" -o "$work/x.json"
expect_code 0 "demo-cho --portfolio" -- "$studio" design "$aac" --method demo-cho --iterations 3 --budget 120 --length 5 --seed 4 --portfolio 2 -o "$work/portfolio.json"
expect_text "$work/out" "most different good designs (--portfolio)" "design --portfolio reports the designs"
python3 -c "import json,sys; p=json.load(open(sys.argv[1]))['portfolio']; sys.exit(0 if 1 <= len(p) <= 2 and p[0]['distance'] == 0 and 'pseudo_reality_median' in p[0] else 1)" "$work/portfolio.json" && pass ||
  fail "design --portfolio records each design with its medians"
expect_code 2 "--portfolio of an objective design" -- "$studio" design "$aac" --method chocolate --budget 60 --portfolio 2 -o "$work/x.json"
# an arena that names its reality model: assessments draw from it
python3 - "$aac" "$work/fixed-aac.json" <<'PY'
import json, sys
arena = json.load(open(sys.argv[1]))
names = ["proximity_noise", "light_noise", "ground_noise", "ground_blur", "proximity_range", "light_gain", "rab_loss", "rab_range", "wheel_noise", "wheel_gain"]
values = [0.05, 0.05, 0.05, 0, 0.05, 1, 0.85, 0.7, 0.05, 1]
arena["reality_model"] = {"format": "swarm-mission-studio/reality-model", "version": 1,
                          "parameters": {n: {"low": v, "high": v, "source": "fixed at the design model"} for n, v in zip(names, values)}}
json.dump(arena, open(sys.argv[2], "w"))
PY
expect_code 0 "assess on an arena that names a fixed reality model" -- "$studio" assess "$work/fixed-aac.json" --fsm-config "--nstates 2 --s0 0 --rwm0 50 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1" --realities 2 --runs 3 --length 20
expect_text "$work/out" "drop: 0" "the arena's own model is the one drawn from (fixed at the design model: no drop)"
python3 -c "import json,sys; a=json.load(open(sys.argv[1])); a['reality_model']['parameters']['rab_loss']['low']='much'; json.dump(a, open(sys.argv[2],'w'))" "$work/fixed-aac.json" "$work/bad-model-aac.json"
expect_code 1 "an arena with a wrong reality model" -- "$studio" validate "$work/bad-model-aac.json"
cat "$work/out" "$work/err" >"$work/both"
expect_text "$work/both" "/reality_model/parameters/rab_loss/low" "a wrong reality model in an arena is named at its field"
# experiment --assess: every design in the design model and in pseudo-realities, both box plots side by side
expect_code 0 "experiment --assess" -- "$studio" experiment aac --designs 1 --iterations 1 --budget 150 --length 5 --methods chocolate,evostick --assess 2 --assess-runs 2 -o "$work/assessed"
expect_text "$work/out" "Objective-Evo	1	" "experiment --assess prints a line per method"
is_png "$work/assessed/boxplot-reality.png" && pass || fail "experiment --assess draws boxplot-reality.png"
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if d['format'] == 'swarm-mission-studio/experiment-assessment' and len(d['designs']) == 2 and all(len(x['pseudo_reality']['scores']) == 2 for x in d['designs']) else 1)" "$work/assessed/assessment.json" && pass ||
  fail "assessment.json holds each design's runs in every pseudo-reality"
expect_code 0 "render-boxplot of an assessment" -- "$studio" render-boxplot "$work/assessed/assessment.json" -o "$work/assessed.png"
expect_code 1 "experiment --assess with a model that does not read is refused before the designs" -- "$studio" experiment aac --designs 1 --budget 150 --methods chocolate --assess 2 --reality-model "$work/model.json" -o "$work/never"
[ ! -e "$work/never" ] && pass || fail "a refused experiment makes no directory"

# portfolio: a Demonstration-Cho result's most different good designs, each assessed
late="$src/docs/results/features-over-late/aac/late-1.json"
expect_code 0 "portfolio of a kept result" -- "$studio" portfolio "$late" --size 2 --realities 1 --runs 1 --seed 4
[ "$(grep -c -- '--nstates' "$work/out")" -eq 2 ] && pass || fail "portfolio --size 2 lists two designs"
expect_text "$work/out" "the best in pseudo-reality: design " "portfolio names the best design in pseudo-reality"
expect_text "$work/out" "the least drop: design " "portfolio names the design that drops least"
expect_code 1 "portfolio of an experiment" -- "$studio" portfolio "$src/docs/results/reduced-experiment/aac/experiment.json"
expect_text "$work/err" "not a Demonstration-Cho result" "portfolio refuses what is not a Demonstration-Cho result"

# render: pictures as PNG; bad input refused, nothing written
expect_code 0 "render sac demo" -- "$studio" render "$src/assets/missions/sac.json" -o "$work/sac.png" --demo 1
is_png "$work/sac.png" && pass || fail "render writes a PNG"
expect_text "$work/out" "800 x 800" "render reports the size"
expect_code 0 "simulate with a trace" -- "$studio" simulate "$aac" --seed 2 --length 5 --trace "$work/trace.json" \
  --fsm-config "--nstates 1 --s0 0 --rwm0 50"
expect_code 0 "render a trace" -- "$studio" render "$aac" --trace "$work/trace.json" -o "$work/trace.png" --width 400 --height 300
is_png "$work/trace.png" && pass || fail "render --trace writes a PNG"
expect_code 1 "render a missing demonstration" -- "$studio" render "$aac" --demo 9 -o "$work/none.png"
expect_text "$work/err" "no demonstration 9" "render names the missing demonstration"
[ ! -e "$work/none.png" ] && pass || fail "a refused render writes nothing"
expect_code 2 "render a zero width" -- "$studio" render "$aac" --width 0 -o "$work/none.png"
expect_code 1 "render a bad trace" -- "$studio" render "$aac" --trace "$aac" -o "$work/none.png"
expect_text "$work/err" "not a trace" "render --trace says what is wrong"
expect_code 0 "render-tplot" -- "$studio" render-tplot "$work/experiment" -o "$work/tplot.png"
is_png "$work/tplot.png" && pass || fail "render-tplot writes a PNG"
expect_code 0 "render-tplot over simulations" -- "$studio" render-tplot "$work/experiment" --x simulations -o "$work/tplot-sims.png"
is_png "$work/tplot-sims.png" && pass || fail "render-tplot --x simulations writes a PNG"
expect_code 0 "render-tplot of a design over simulations" -- "$studio" render-tplot "$work/demo-whole.json" --x simulations -o "$work/tplot-design.png"
expect_code 0 "render-tplot of two protocols' designs on one axis" -- "$studio" render-tplot "$work/demo-whole.json" "$work/demo-thesis.json" --x simulations -o "$work/tplot-two.png"
is_png "$work/tplot-two.png" && pass || fail "render-tplot of several results writes a PNG"
expect_code 1 "render-tplot with one result that is not one" -- "$studio" render-tplot "$work/demo-whole.json" "$aac" -o "$work/z.png"
expect_text "$work/err" "$aac: not a design result or an experiment" "render-tplot names the file that is not a result"
expect_code 1 "render-tplot over simulations of an experiment that did not record them" -- "$studio" render-tplot "$src/docs/results/reduced-experiment/aac" --x simulations -o "$work/z.png"
expect_text "$work/err" "draw it over iterations" "render-tplot says what an old experiment cannot give"
expect_code 2 "render-tplot --x of something else" -- "$studio" render-tplot "$work/experiment" --x seconds -o "$work/z.png"
expect_code 0 "render-boxplot" -- "$studio" render-boxplot "$work/experiment" -o "$work/box.png"
is_png "$work/box.png" && pass || fail "render-boxplot writes a PNG"
expect_code 1 "render-boxplot of a design result" -- "$studio" render-boxplot "$aac" -o "$work/none.png"
expect_text "$work/err" "not an experiment" "render-boxplot says what the file is not"
expect_code 3 "render-tplot of a missing file" -- "$studio" render-tplot "$work/nowhere.json" -o "$work/none.png"
# render-reward: a Demonstration-Cho result's learned reward over the floor (the preset's arena found by its name)
kept="$src/docs/results/protocols/continue-3.json"
expect_code 0 "render-reward" -- "$studio" render-reward "$kept" --cell 0.1 --width 500 --height 400 -o "$work/reward.png"
is_png "$work/reward.png" && pass || fail "render-reward writes a PNG"
expect_code 1 "render-reward of an iteration the design has not" -- "$studio" render-reward "$kept" --iteration 99 -o "$work/none.png"
expect_text "$work/err" "there is no iteration 99: the design's last is 10" "render-reward names the last iteration"
expect_code 1 "render-reward of an experiment" -- "$studio" render-reward "$src/docs/results/reduced-experiment/aac/experiment.json" -o "$work/none.png"
expect_text "$work/err" "not a Demonstration-Cho design" "render-reward says what the file is not"
expect_code 1 "render-reward on another arena" -- "$studio" render-reward "$kept" --arena "$src/assets/missions/homing.json" -o "$work/none.png"
[ ! -e "$work/none.png" ] && pass || fail "a refused render-reward writes no file"
expect_code 0 "render-fsm" -- "$studio" render-fsm --fsm-config "--nstates 2 --s0 0 --rwm0 50 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1" -o "$work/fsm.png"
is_png "$work/fsm.png" && pass || fail "render-fsm writes a PNG"
expect_code 1 "render-fsm of a bad PFSM" -- "$studio" render-fsm --fsm-config "--nstates 2 --s0 9" -o "$work/none.png"
expect_text "$work/err" "--fsm-config" "render-fsm names the option"

# A result carries the arena it was designed on, --length and all: render-reward, render-fsm
# --usage, simulate and --resume need nothing else.
expect_code 0 "a short design with --length" -- "$studio" design --method demo-cho "$aac" --iterations 1 --budget 120 --length 5 --seed 2 --threads 1 -o "$work/short.json"
expect_text "$work/short.json" '"arena_as_designed"' "the result carries its arena"
expect_code 0 "render-reward from the result alone" -- "$studio" render-reward "$work/short.json" --cell 0.2 --width 300 --height 240 -o "$work/short-reward.png"
expect_code 0 "render-fsm --usage of the result's best design" -- "$studio" render-fsm --usage "$work/short.json" --runs 1 --json
expect_text "$work/out" '"states"' "render-fsm --usage RESULT measures the best design"
expect_code 0 "simulate the result's best design on its arena" -- "$studio" simulate "$work/short.json" --runs 2
expect_text "$work/out" "Mean " "simulate RESULT runs its best controller"
expect_code 0 "resume from the result alone" -- "$studio" design --method demo-cho --resume "$work/short.json" --iterations 2 --budget 120 --seed 2 --threads 1 -o "$work/short.json"
expect_text "$work/err" "resuming $work/short.json after iteration 1" "the resume needs no ARENA"
# A result made with a retired setting opens and renders, and is not resumed.
sed 's/^ "patience": 3,$/ "patience": 3,\n "warm_start": "fresh",/' "$work/short.json" >"$work/retired.json"
expect_code 0 "render-tplot of a retired setting's result" -- "$studio" render-tplot "$work/retired.json" -o "$work/retired.png"
expect_code 1 "resume of a retired setting's result" -- "$studio" design --method demo-cho --resume "$work/retired.json" --iterations 3 --budget 120 --seed 2 -o "$work/retired.json"
expect_text "$work/err" "it was made with --warm-start fresh, which this studio no longer runs (the studio at commit" "the refusal names the setting and the studio that resumes it"
expect_code 1 "an old result without its arena, on no preset" -- "$studio" simulate "$src/tests/data/missing-arena-result.json"
expect_text "$work/err" "give the arena file" "an old result's missing arena is named"

# simplify, and render-fsm's views of what a PFSM uses (docs/design.md, "The pruned PFSM").
unreachable="--nstates 2 --s0 0 --rwm0 50 --s1 2 --n1 1 --n1x0 0 --c1x0 5 --p1x0 0.3"
expect_code 0 "simplify" -- "$studio" simplify "$aac" --fsm-config "$unreachable"
expect_text "$work/out" "--nstates 1 --s0 0 --rwm0 50" "simplify prints the smaller PFSM first"
expect_text "$work/out" "removed state 1: no transition leads to it" "simplify says what it removed and why"
expect_code 1 "simplify of a bad PFSM" -- "$studio" simplify "$aac" --fsm-config "--nstates 2 --s0 0"
expect_text "$work/err" "--fsm-config: token 5" "simplify names the bad token"
expect_code 3 "simplify of a missing arena" -- "$studio" simplify "$work/missing.json" --fsm-config "--nstates 1 --s0 1"
expect_text "$work/err" "cannot read" "simplify names the missing file"
expect_code 0 "render-fsm --usage --json" -- "$studio" render-fsm --fsm-config "$unreachable" --usage "$aac" --runs 1 --json
expect_text "$work/out" '"robot_ticks"' "render-fsm --usage prints the counts"
expect_code 2 "render-fsm without a picture or the figures" -- "$studio" render-fsm --fsm-config "$unreachable"
expect_code 0 "render-fsm --arena --usage" -- "$studio" render-fsm --fsm-config "$unreachable" --arena "$aac" --usage "$aac" --runs 1 -o "$work/usage.png"
is_png "$work/usage.png" && pass || fail "render-fsm --usage writes a PNG"
[ ! -e "$work/none.png" ] && pass || fail "no picture from bad input"

echo "$passes passed, $failures failed"
[ "$failures" -eq 0 ]
