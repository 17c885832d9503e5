#!/usr/bin/env bash
# Prints the SHA-256 of trajectory.csv and events.csv of every shipped scenario, run with
# 1 and 2 threads, one line each: "<scenario> threads=<T> <file> <digest>".
# Refactors that promise byte-identical output compare this listing before and after:
#   scripts/output_digests.sh target/release/swarmsim > before.txt   (on the old commit)
#   scripts/output_digests.sh target/release/swarmsim > after.txt && diff before.txt after.txt
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${1:-target/release/swarmsim}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for scenario in $(find scenarios -name '*.toml' ! -path '*/campaigns/*' | sort); do
    grep -q '^\[simulation\]' "$scenario" || continue
    for threads in 1 2; do
        out="$work/run"
        "$bin" run "$scenario" --out "$out" --threads "$threads" --quiet --force >/dev/null
        for file in trajectory.csv events.csv; do
            if [[ -f "$out/$file" ]]; then
                echo "$scenario threads=$threads $file $(sha256sum "$out/$file" | cut -d' ' -f1)"
            fi
        done
        rm -rf "$out"
    done
done
