#!/usr/bin/env bash
# Recording cost and file size of CSV against Parquet, side by side in one session:
#   the 10k Poisson-field swarm recording every step for 5 s, and
#   the 100k Poisson-field swarm recording every 10 steps for its 10 s,
# each with a CSV trajectory, a Parquet trajectory and no trajectory. Prints one line per
# run: robot-steps/s (from summary.json), trajectory bytes per row, peak RSS.
# Usage: scripts/record_format_benchmark.sh [path/to/swarmsim] [threads] [10k|100k]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-target/release/swarmsim}
threads=${2:-2}
only=${3:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

variant() { # source record_every duration trajectory(true|false) -> scenario path
    local out="$work/$(basename "$1" .toml)-$2-$4.toml"
    sed -e "s/^record_every = .*/record_every = $2/" -e "s/^duration = .*/duration = $3/" \
        -e "/^\[output\]/,/^$/d" "$1" > "$out"
    printf '\n[output]\ntrajectory = %s\n' "$4" >> "$out"
    echo "$out"
}

printf '%-28s %-10s %14s %14s %14s\n' scenario trajectory robot-steps/s bytes/row "peak RSS (MB)"
for spec in "scenarios/swarm/swarm_10k_poisson_field.toml 1 5" \
            "scenarios/swarm/swarm_100k_poisson_field.toml 10 10"; do
    set -- $spec
    if [ -n "$only" ]; then case "$1" in *"_${only}_"*) ;; *) continue ;; esac; fi
    for mode in csv parquet none; do
        if [ "$mode" = none ]; then
            scenario=$(variant "$1" "$2" "$3" false); format=csv
        else
            scenario=$(variant "$1" "$2" "$3" true); format=$mode
        fi
        out="$work/run"
        rm -rf "$out"
        /usr/bin/time -v -o "$work/time.txt" "$bin" run "$scenario" --out "$out" --quiet \
            --threads "$threads" --format "$format"
        rss_kb=$(awk -F': ' '/Maximum resident set size/ {print $2}' "$work/time.txt")
        python3 - "$out" "$mode" "$(basename "$1" .toml)" "$rss_kb" "$2" <<'PY'
import json, os, sys
out, mode, name, rss_kb, every = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5])
s = json.load(open(os.path.join(out, "summary.json")))
records = s["steps"] // every + 1 + (1 if s["steps"] % every else 0)
rows = s["robots"] * records
size = next((os.path.getsize(os.path.join(out, f"trajectory.{e}")) for e in ("csv", "parquet")
             if os.path.exists(os.path.join(out, f"trajectory.{e}"))), None)
per_row = f"{size / rows:.1f}" if size is not None else "-"
print(f"{name:<28} {mode:<10} {s['robot_steps_per_s']:>14.3e} {per_row:>14} {rss_kb / 1024:>14.0f}")
PY
    done
done
