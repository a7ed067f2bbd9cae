#!/usr/bin/env bash
# Regenerates the stored reference outputs of the cross-checker's cases, reference_data/<code>/<case>/
# (metrics.json, series.json, PROVENANCE.md), by running each case in every code with --store-reference.
# Needs esys-particle, liggghts and yade (Debian packages). usage: compare/store_references.sh [CASE...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
cargo build --release --quiet
cases=${*:-two_normal two_oblique two_oblique_rolling column_tiny}
for c in $cases; do
    ./target/release/esys-rs compare "compare/cases/$c.toml" --out "runs/reference_$c" --store-reference
done
