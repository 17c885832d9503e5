"""What writing a run directory from Python costs, against `swarmsim run` of the same run.

    python python/benchmarks/run_directory.py [--steps 200] [--runs 3] [--threads 2]

On scenarios/swarm/swarm_10k_poisson_field.toml, interleaved, for each run: the command
line (`swarmsim run --out`, a process of its own), `Simulation(out=...)` stepped in
`step(10)` calls with the built-in controller and finished by its `with` block, and the
same loop without `out`. Prints the median wall time of each and the summaries'
`wall_time_s` (stepping only), and checks that the two trajectory.csv files are equal.
"""

import argparse
import json
import os
import pathlib
import statistics
import subprocess
import tempfile
import time

import swarmsim

REPO = pathlib.Path(__file__).resolve().parents[2]
SWARM = REPO / "scenarios" / "swarm" / "swarm_10k_poisson_field.toml"
BINARY = pathlib.Path(os.environ.get("SWARMSIM_BIN", REPO / "target" / "release" / "swarmsim"))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args()
    duration = args.steps * 0.01
    overrides = {"simulation.duration": duration}
    times: dict[str, list[float]] = {"cli": [], "python_out": [], "python": []}
    stepping: dict[str, list[float]] = {"cli": [], "python_out": []}
    for _ in range(args.runs):
        with tempfile.TemporaryDirectory() as tmp:
            cli_out, py_out = pathlib.Path(tmp, "cli"), pathlib.Path(tmp, "py")
            start = time.perf_counter()
            subprocess.run(
                [BINARY, "run", SWARM, "--out", cli_out, "--threads", str(args.threads), "--quiet",
                 "--set", f"simulation.duration={duration}"],
                check=True,
                capture_output=True,
            )
            times["cli"].append(time.perf_counter() - start)
            start = time.perf_counter()
            with swarmsim.Simulation(SWARM, overrides=overrides, threads=args.threads, out=py_out) as sim:
                while sim.steps < sim.total_steps and sim.step(10):
                    pass
            times["python_out"].append(time.perf_counter() - start)
            for name, out in [("cli", cli_out), ("python_out", py_out)]:
                stepping[name].append(json.loads((out / "summary.json").read_text())["wall_time_s"])
            same = (py_out / "trajectory.csv").read_bytes() == (cli_out / "trajectory.csv").read_bytes()
            assert same, "the trajectories differ"
            start = time.perf_counter()
            sim = swarmsim.Simulation(SWARM, overrides=overrides, threads=args.threads)
            while sim.steps < sim.total_steps:
                sim.step(10)
            times["python"].append(time.perf_counter() - start)
    for name, values in times.items():
        line = f"{name:>10}: {statistics.median(values):.3f} s wall"
        if name in stepping:
            line += f", wall_time_s {statistics.median(stepping[name]):.3f} s"
        print(line)
    print("trajectory.csv identical in every run")


if __name__ == "__main__":
    main()
