#!/usr/bin/env python3
"""The baseline comparison's tables: one Markdown table per campaign directory.

Reads DIR/results.csv (`swarmsim sweep merge DIR`) of a compare_*.toml campaign and
prints, per law and density, the mean ± sample standard deviation over the seeds of
each metric (`–` where no seed measured it; `(n=k)` when only k of the seeds did). Success is
the percentage of robots at their goals at the end.

    scripts/comparison_table.py runs/compare/doorway [runs/compare/blocks ...]
"""

import csv
import json
import math
import sys

LAWS = ["paper", "orca", "cbf", "social_force"]
COLUMNS = [
    ("success", "navigation.success_rate", 100.0, 0),
    ("collisions robot-robot", "collisions.robot_robot", 1.0, 1),
    ("collisions robot-obstacle", "collisions.robot_obstacle", 1.0, 1),
    ("min gap obstacle (m)", "min_gap", 1.0, 3),
    ("min gap robot (m)", "min_robot_gap", 1.0, 3),
    ("time to goal mean (s)", "navigation.time_to_goal.mean", 1.0, 0),
    ("time to goal p90 (s)", "navigation.time_to_goal.p90", 1.0, 0),
    ("path ratio mean", "navigation.path_ratio.mean", 1.0, 3),
    ("stuck", "navigation.stuck.count", 1.0, 1),
    ("robot-steps/s (M)", "robot_steps_per_s", 1e-6, 2),
]
# Flows without goals (the crossing): robots trapped, and robots at their v_des sensing
# nothing at the end, in place of the navigation metrics.
FLOW_COLUMNS = [c for c in COLUMNS if not c[1].startswith("navigation.")]
FLOW_COLUMNS[0:0] = [("trapped", "trapped.count", 1.0, 1), ("converged", "converged", 1.0, 1)]


def number(text):
    try:
        value = float(text)
    except ValueError:
        return None
    return value if math.isfinite(value) else None


def cell(values, scale, digits, seeds):
    values = [v * scale for v in values if v is not None]
    if not values:
        return "–"
    mean = sum(values) / len(values)
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (len(values) - 1)) if len(values) > 1 else 0.0
    text = f"{mean:.{digits}f} ± {sd:.{digits}f}"
    return text if len(values) == seeds else f"{text} (n={len(values)})"


def campaign_law(directory):
    """The law a campaign without a law axis fixes in its `[set]`."""
    with open(f"{directory}/campaign.json") as f:
        return json.load(f)["set"]["controller.law"].strip('"')


def table(directory):
    with open(f"{directory}/results.csv", newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["status"] == "completed"]
    density = next(k for k in rows[0] if k.startswith("spawn.") and k.endswith(".count"))
    groups = {}
    for r in rows:
        law = r.get("controller.law") or campaign_law(directory)
        groups.setdefault((law, int(float(r[density]))), []).append(r)
    seeds = max(len(g) for g in groups.values())
    columns = COLUMNS if "navigation.success_rate" in rows[0] else FLOW_COLUMNS
    head = ["law", "robots"] + [c[0] for c in columns] + ["infeasible steps"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    counts = sorted({d for _, d in groups}, reverse=True)
    for d in counts:
        for law in LAWS:
            g = groups.get((law, d))
            if not g:
                continue
            cells = [law.replace("_", " "), str(int(float(g[0]["robots"])))]
            cells += [cell([number(r[key]) for r in g], s, n, seeds) for _, key, s, n in columns]
            solved = [number(r.get("controller.solved", "")) for r in g]
            infeasible = [number(r.get("controller.infeasible", "")) for r in g]
            shares = [i / s for i, s in zip(infeasible, solved) if i is not None and s]
            cells.append(cell(shares, 100.0, 1, seeds) + " %" if shares else "–")
            print("| " + " | ".join(cells) + " |")
    print()


for directory in sys.argv[1:]:
    print(f"{directory}:\n")
    table(directory)
