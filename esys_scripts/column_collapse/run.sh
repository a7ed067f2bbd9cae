#!/usr/bin/env bash
# Runs the column-collapse deck with esys-rs in a fresh folder runs/column_<variant>_<time>/ and
# prints its report. usage: esys_scripts/column_collapse/run.sh [small|bench] [NSTEPS]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
variant=${1:-small}
cargo build --release --quiet --manifest-path "$root/Cargo.toml"
out="$root/runs/column_${variant}_$(date +%Y%m%d-%H%M%S)"
mkdir -p "$out"
cp "$here"/*.py "$here"/*.geo "$out"/
cd "$out"
time "$root/target/release/esys-rs" run column.py "$variant" ${2:+"$2"}
echo
cat report.md
echo
echo "outputs in $out"
