#!/usr/bin/env python3
"""Which of a Demonstration-Cho design's iterations to keep.

For each result file (studio design --method demo-cho -o FILE), scores on the mission's
objective the design each selection rule picks among the iterations' designs, on the same
held-out runs as `studio design --evaluate` (RUNS runs from seed SEED), and prints per rule
the median over the files and per file what each rule picked:
  lowest-t      the design of the lowest t so far (the thesis's rule, design-core.md 4.4);
  epsilon-step  the lowest t's, counting only iterations whose t passes the epsilon progress
                test (more than the file's epsilon below the last such t);
  last          the last iteration's design.
A design picked twice is simulated once. The arena is the preset the file names
(assets/missions/NAME.json) unless --arena gives it.
Usage: demo_cho_selection.py STUDIO RESULT.json... [--arena FILE] [--runs 100] [--seed 100000]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def picks(t_curve, epsilon):
    """The iteration each rule keeps: lowest t (the earliest on a tie), epsilon-step, last."""
    lowest = min(range(len(t_curve)), key=lambda k: (t_curve[k]["t"], k))
    stepped, since = 0, t_curve[0]["t"]
    for k in range(1, len(t_curve)):
        t = t_curve[k]["t"]
        if t + epsilon < since - 1e-9 * max(1.0, since):
            stepped, since = k, t
    return {"lowest-t": lowest, "epsilon-step": stepped, "last": len(t_curve) - 1}


def held_out(studio, arena, design, runs, seed, scores):
    key = (arena, design)
    if key not in scores:
        out = subprocess.run([studio, "simulate", arena, "--fsm-config", design, "--seed", str(seed), "--runs", str(runs)],
                             capture_output=True, text=True, check=True).stdout
        last = out.strip().splitlines()[-1].split()  # "Mean M SD S"
        scores[key] = float(last[1])
    return scores[key]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("studio")
    parser.add_argument("results", nargs="+")
    parser.add_argument("--arena")
    parser.add_argument("--runs", type=int, default=100)
    parser.add_argument("--seed", type=int, default=100000)
    a = parser.parse_args()
    scores, rows = {}, []
    for path in a.results:
        d = json.load(open(path))
        curve = d.get("t_curve", [])
        if d.get("method") != "demo-cho" or not curve or "design" not in curve[0]:
            print(f"{path}: not a Demonstration-Cho result with its iterations' designs", file=sys.stderr)
            return 1
        arena = a.arena or os.path.join(ROOT, "assets", "missions", d["arena"].lower() + ".json")
        chosen = picks(curve, d.get("epsilon", 0.0))
        rows.append((path, d.get("epsilon", 0.0), chosen,
                     {rule: held_out(a.studio, arena, curve[k]["design"], a.runs, a.seed, scores) for rule, k in chosen.items()}))
    print(f"held-out score ({a.runs} runs from seed {a.seed}) of the design each rule keeps, over {len(rows)} designs")
    for rule in ("lowest-t", "epsilon-step", "last"):
        print(f"{rule:13s} median {statistics.median(r[3][rule] for r in rows):10.1f}")
    print(f"\n{'file':36s} {'epsilon':>7s}  " + "  ".join(f"{r:>21s}" for r in ("lowest-t", "epsilon-step", "last")))
    for path, epsilon, chosen, score in rows:
        cells = "  ".join(f"{'it ' + str(chosen[r]) + ': ' + format(score[r], '.1f'):>21s}" for r in ("lowest-t", "epsilon-step", "last"))
        print(f"{os.path.basename(path):36s} {epsilon:7.3f}  {cells}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
