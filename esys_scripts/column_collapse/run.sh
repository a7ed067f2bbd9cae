#!/usr/bin/env bash
# The main job: the paper's column collapse (collapse.py, with rolling resistance) on the CASE.md
# "physics" column (5058 particles, the shared settled packing, ~300k steps), run by esys-rs in a
# fresh folder runs/collapse_<time>/, then analysed (esys-rs analyze) and its summary printed.
# usage: esys_scripts/column_collapse/run.sh [key=value ...]   (collapse.py parameters, e.g. eta=0)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
cargo build --release --quiet --manifest-path "$root/Cargo.toml"
out="$root/runs/collapse_$(date +%Y%m%d-%H%M%S)"
mkdir -p "$out"
cp "$here"/collapse.py "$here"/small_settled.geo "$out"/
cd "$out"
start=$(date +%s.%N)
"$root/target/release/esys-rs" run collapse.py "$@"
awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f\n", b - a }' > wall_s.txt
"$root/target/release/esys-rs" analyze .
echo
cat analysis/summary.md
echo
echo "outputs in $out (report: analysis/summary.html)"
