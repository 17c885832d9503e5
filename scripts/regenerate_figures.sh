#!/usr/bin/env bash
# Regenerates the README figures in docs/ from the shipped scenarios:
#   docs/<paper scenario>_{trajectory,velocity,gap}.png  for every scenarios/paper/*.toml
#   docs/<swarm scenario>_{density,collisions}.png       for one swarm scenario
# Usage: scripts/regenerate_figures.sh   (SWARM=path/to/swarm.toml to pick another swarm)
set -euo pipefail
cd "$(dirname "$0")/.."

swarm="${SWARM:-scenarios/swarm/swarm_600_mixed_field.toml}"
cargo build --release --quiet
bin=target/release/swarmsim
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p docs

# figures SCENARIO FIGURE...: runs the scenario, plots it, copies the named PNGs.
figures() {
    local scenario="$1"
    shift
    local name
    name="$(basename "$scenario" .toml)"
    echo "== $name"
    "$bin" run "$scenario" --out "$work/$name" --quiet
    "$bin" plot "$work/$name" --out "$work/$name/plots" >/dev/null
    for figure in "$@"; do
        cp "$work/$name/plots/$figure.png" "docs/${name}_$figure.png"
        echo "docs/${name}_$figure.png"
    done
}

for scenario in scenarios/paper/*.toml; do
    figures "$scenario" trajectory velocity gap
done
figures "$swarm" density collisions
