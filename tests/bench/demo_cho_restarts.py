#!/usr/bin/env python3
"""What Demonstration-Cho's restarts gave an experiment's designs.

For each demo-cho design of an experiment run with --restarts (studio experiment ... --restarts
R -o DIR), finds the iteration where --patience first ended its line, which is where the same
design without restarts ends (up to there the two are the same design), and scores on the
mission's objective, on the same held-out runs as `studio summary DIR --rescore` (RUNS runs
from seed SEED), the best design at that iteration and the design the experiment kept at the
end. With --epsilon E (the design's epsilon: the demonstrations' standard error, which
experiment.json does not hold), also the design the epsilon rule keeps, where a design
of a new line takes over from an earlier line's best only with t lower by more than E (an
experiment made before that rule kept the lowest t). Prints per design the stop, the best t,
scores and simulations, then the medians. Needs experiment.json's iteration_designs (written
since 2026-12-22) and the progress test `lower`.
Usage: demo_cho_restarts.py STUDIO DIR [--arena FILE] [--runs 100] [--seed 100000] [--epsilon E]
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


def kept_by_rule(t_curve, stop, epsilon):
    """The best design's iteration when a new line (after `stop`) takes over only by more than epsilon."""
    best = best_until(t_curve, len(t_curve) - 1 if stop is None else stop)
    for k in range(stop + 1 if stop is not None else len(t_curve), len(t_curve)):
        across = best <= stop
        if t_curve[k] < t_curve[best] and (not across or t_curve[k] < t_curve[best] - epsilon):
            best = k
    return best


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
    parser.add_argument("--epsilon", type=float)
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
            print(f"{a.dir}: design {d['design']} has no iteration_designs (an experiment.json written before 2026-12-22)", file=sys.stderr)
            return 1
        stop = first_stop(curve, e["patience"])
        last = len(curve) - 1
        before = best_until(curve, last if stop is None else stop)
        if d["controller"] not in designs:
            print(f"{a.dir}: design {d['design']}: its controller is none of its iterations' designs", file=sys.stderr)
            return 1
        after = designs.index(d["controller"])
        row = {"design": d["design"], "stop": stop, "t_before": curve[before], "t_after": curve[after],
               "before": held_out(a.studio, arena, designs[before], a.runs, a.seed, scores),
               "after": held_out(a.studio, arena, designs[after], a.runs, a.seed, scores),
               "sims_before": sims[last if stop is None else stop], "sims_after": sims[last], "iterations": last}
        if a.epsilon is not None:
            rule = kept_by_rule(curve, stop, a.epsilon)
            row["t_rule"], row["rule"] = curve[rule], held_out(a.studio, arena, designs[rule], a.runs, a.seed, scores)
        rows.append(row)
    print(f"{e['arena']}: held-out score ({a.runs} runs from seed {a.seed}) of each design at its first stop "
          f"(--patience {e['patience']}; the design without restarts) and at its end (--restarts {e.get('restarts', 0)})")
    rule = a.epsilon is not None
    print(f"{'design':>6s} {'stop':>5s} {'t at stop':>10s} {'score':>10s} {'sims':>6s}   {'t kept':>10s} {'score':>10s} {'sims':>6s} {'iterations':>10s}"
          + (f"   {'t, rule':>10s} {'score':>10s}" if rule else ""))
    for r in rows:
        stop = "-" if r["stop"] is None else str(r["stop"])
        print(f"{r['design']:6d} {stop:>5s} {r['t_before']:10.4f} {r['before']:10.1f} {r['sims_before']:6d}   "
              f"{r['t_after']:10.4f} {r['after']:10.1f} {r['sims_after']:6d} {r['iterations']:10d}"
              + (f"   {r['t_rule']:10.4f} {r['rule']:10.1f}" if rule else ""))
    labels = [("before", "at the first stop"), ("after", "kept at the end")] + ([("rule", f"by the rule (E {a.epsilon:g})")] if rule else [])
    for key, label in labels:
        sims = statistics.median(r["sims_" + ("before" if key == "before" else "after")] for r in rows)
        print(f"median {label:22s} score {statistics.median(r[key] for r in rows):10.1f}, simulations {sims:8.0f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
