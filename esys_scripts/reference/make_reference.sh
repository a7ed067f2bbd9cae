#!/usr/bin/env bash
# Regenerates reference_data/esys/<case>/{A,B}/ by running every case of cases.txt with Debian's
# esys-particle, in two worker layouts (A and B): the A outputs are the reference, and where A and
# B stop agreeing is each file's "chaos floor" (what the tests allow beyond it is derived from it).
# usage: esys_scripts/reference/make_reference.sh [CASE...]     (needs: apt-get install esys-particle)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
out="$root/reference_data/esys"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
version=$(dpkg-query -W -f '${Version}' esys-particle 2>/dev/null || echo unknown)
run_one() { # case deck nworkers layout extra...
  local case=$1 deck=$2 nw=$3 layout=$4; shift 4
  local work; work=$(mktemp -d)
  cp "$here"/*.py "$here"/*.geo "$work"/
  ( cd "$work" && timeout 1200 mpirun --oversubscribe -np $((nw + 1)) /usr/bin/esysparticle "$deck" "$@" "$nw" < /dev/null \
      > run.log 2>&1 ) || { echo "ESyS failed on $case ($layout):"; tail -20 "$work/run.log"; exit 1; }
  rm -rf "$out/$case/$layout"; mkdir -p "$out/$case/$layout"
  ( cd "$work" && rm -f *.py *.geo && mv ./* "$out/$case/$layout/" )
  rm -rf "$work"
  echo "mpirun --oversubscribe -np $((nw + 1)) esysparticle $deck $* $nw" > "$out/$case/$layout/COMMAND"
}
grep -v '^#' "$here/cases.txt" | while read -r case deck a b extra; do
  [ -z "$case" ] && continue
  if [ $# -gt 0 ] && [[ ! " $* " == *" $case "* ]]; then continue; fi
  echo "== $case"
  run_one "$case" "$deck" "$a" A $extra
  run_one "$case" "$deck" "$b" B $extra
  cat > "$out/$case/PROVENANCE.md" <<TXT
# $case
- Produced by: Debian package esys-particle $version (it reports itself as ESyS-Particle 2.3.4)
- Deck: esys_scripts/reference/$deck $extra
- A: \`$(cat "$out/$case/A/COMMAND")\` — the reference outputs
- B: \`$(cat "$out/$case/B/COMMAND")\` — the same deck in another worker layout, to measure the chaos floor
- Date: $(date -u +%Y-%m-%d), machine: $(nproc) cores, $(uname -m)
- Regenerate: \`esys_scripts/reference/make_reference.sh $case\`
TXT
done
