#!/usr/bin/env python3
"""What Demonstration-Cho's restarts gave an experiment's designs (issue 20, session 24).

For each demo-cho design of an experiment run with --restarts (studio experiment ... --restarts
R -o DIR), finds the iteration where --patience first ended its line, which is where the same
design without restarts ends (up to there the two are the same design), and scores on the
mission's objective, on the same held-out runs as `studio summary DIR --rescore` (RUNS runs
from seed SEED), the best design at that iteration and the best design at the end. Prints per
design the stop, both best t, both scores and both simulation counts, then the medians.
Needs experiment.json's iteration_designs (written since session 24) and the progress test
`lower` (the epsilon of `epsilon` is not in experiment.json).
Usage: demo_cho_restarts.py STUDIO DIR [--arena FILE] [--runs 100] [--seed 100000]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def first_stop(t_curve, patience):
    """The first iteration where `patience` iterations in a row brought no lower t, or None."""
    last_progress, best = 0, t_curve[0]
    for i in range(1, len(t_curve)):
        if t_curve[i] < best - 1e-9 * max(1.0, best):
            last_progress, best = i, t_curve[i]
        if patience > 0 and i - last_progress >= patience:
            return i
    return None


def best_until(t_curve, last):
    """The lowest t's iteration among 0..last (the earliest on a tie, as the loop keeps it)."""
    return min(range(last + 1), key=lambda k: (t_curve[k], k))


def held_out(studio, arena, design, runs, seed, scores):
    if design not in scores:
        out = subprocess.run([studio, "simulate", arena, "--fsm-config", design, "--seed", str(seed), "--runs", str(runs)],
                             capture_output=True, text=True, check=True).stdout
        scores[design] = float(out.strip().splitlines()[-1].split()[1])  # "Mean M SD S"
    return scores[design]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("studio")
    parser.add_argument("dir")
    parser.add_argument("--arena")
    parser.add_argument("--runs", type=int, default=100)
    parser.add_argument("--seed", type=int, default=100000)
    a = parser.parse_args()
    e = json.load(open(os.path.join(a.dir, "experiment.json")))
    if e.get("progress", "lower") != "lower":
        print(f"{a.dir}: progress '{e['progress']}' is not lower; only lower's stop is worked out here", file=sys.stderr)
        return 1
    arena = a.arena or os.path.join(ROOT, "assets", "missions", e["arena"].lower() + ".json")
    scores, rows = {}, []
    for d in e["designs"]:
        if d["method"] != "demo-cho":
            continue
        curve, designs, sims = d.get("t_curve", []), d.get("iteration_designs", []), d.get("simulations", [])
        if not curve or len(designs) != len(curve):
            print(f"{a.dir}: design {d['design']} has no iteration_designs (an experiment.json written before session 24)", file=sys.stderr)
            return 1
        stop = first_stop(curve, e["patience"])
        last = len(curve) - 1
        before = best_until(curve, last if stop is None else stop)
        after = best_until(curve, last)
        if designs[after] != d["controller"]:
            print(f"{a.dir}: design {d['design']}: the lowest t's design is not the experiment's controller", file=sys.stderr)
            return 1
        rows.append({"design": d["design"], "stop": stop, "t_before": curve[before], "t_after": curve[after],
                     "before": held_out(a.studio, arena, designs[before], a.runs, a.seed, scores),
                     "after": held_out(a.studio, arena, designs[after], a.runs, a.seed, scores),
                     "sims_before": sims[last if stop is None else stop], "sims_after": sims[last], "iterations": last})
    print(f"{e['arena']}: held-out score ({a.runs} runs from seed {a.seed}) of each design at its first stop "
          f"(--patience {e['patience']}; the design without restarts) and at its end (--restarts {e.get('restarts', 0)})")
    print(f"{'design':>6s} {'stop':>5s} {'t at stop':>10s} {'score':>10s} {'sims':>6s}   {'t at end':>10s} {'score':>10s} {'sims':>6s} {'iterations':>10s}")
    for r in rows:
        stop = "-" if r["stop"] is None else str(r["stop"])
        print(f"{r['design']:6d} {stop:>5s} {r['t_before']:10.4f} {r['before']:10.1f} {r['sims_before']:6d}   "
              f"{r['t_after']:10.4f} {r['after']:10.1f} {r['sims_after']:6d} {r['iterations']:10d}")
    for key, label in (("before", "at the first stop"), ("after", "at the end")):
        print(f"median {label:18s} score {statistics.median(r[key] for r in rows):10.1f}, "
              f"simulations {statistics.median(r['sims_' + key] for r in rows):8.0f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
