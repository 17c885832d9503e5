#!/usr/bin/env python3
"""Prints the navigation metrics of run directories as a Markdown table.

Usage: scripts/navigation_table.py RUN_DIR...

Each RUN_DIR holds a finished run's summary.json (`swarmsim run ... --out RUN_DIR`).
A run without goals (constant `v_des` flows) shows its collisions and gaps only.
"""

import json
import sys
from pathlib import Path


def number(value, digits=1):
    return "–" if value is None else f"{value:.{digits}f}"


def row(run_dir: Path) -> str:
    summary = json.loads((run_dir / "summary.json").read_text())
    nav = summary.get("navigation")
    collisions = summary["collisions"]
    hits = f"{collisions['robot_obstacle']} / {collisions['robot_robot']}"
    gaps = f"{number(summary.get('min_gap'), 3)} / {number(summary.get('min_robot_gap'), 3)}"
    trapped = summary["trapped"]["count"]
    if nav is None:
        cells = ["–"] * 6
    else:
        tt, extra, ratio = nav["time_to_goal"], nav["extra_time"], nav["path_ratio"]
        finite = nav["robots_with_final_goals"]
        cells = [
            f"{nav['arrived']}/{finite} ({100 * (nav['success_rate'] or 0):.0f}%)",
            f"{number(tt['mean'])} / {number(tt['p90'])}",
            number(nav["makespan"]),
            f"{number(extra['mean'])} / {number(extra['p90'])}",
            f"{number(ratio['mean'], 3)} / {number(ratio['p90'], 3)}",
            str(nav["stuck"]["count"]),
        ]
    ended = nav["ended_by"] if nav else "duration"
    name = run_dir.name
    return "| " + " | ".join(
        [name, str(summary["robots"]), f"{summary['sim_time']:.0f} ({ended})", *cells,
         str(trapped), hits, gaps]
    ) + " |"


def main() -> None:
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    print(
        "| scenario | robots | ran (s, ended by) | arrived | time to goal mean / p90 (s) "
        "| makespan (s) | extra time mean / p90 (s) | path ratio mean / p90 | stuck "
        "| trapped | collisions obstacle / robot | min gap obstacle / robot (m) |"
    )
    print("|" + "---|" * 12)
    for arg in sys.argv[1:]:
        print(row(Path(arg)))


if __name__ == "__main__":
    main()
