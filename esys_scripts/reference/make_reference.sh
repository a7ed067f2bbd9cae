#!/usr/bin/env bash
# Regenerates reference_data/esys/<case>/{A,B}/ by running every case of cases.txt with Debian's
# esys-particle, in two worker layouts (A and B): the A outputs are the reference, and where A and
# B stop agreeing is each file's "chaos floor" (what the tests allow beyond it is derived from it).
# usage: esys_scripts/reference/make_reference.sh [CASE...]     (needs: apt-get install esys-particle)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
scripts="$root/esys_scripts"
out="$root/reference_data/esys"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
version=$(dpkg-query -W -f '${Version}' esys-particle 2>/dev/null || echo unknown)
run_one() { # case deck workers dir deck-args...
  local case=$1 deck=$2 nw=$3 layout=$4; shift 4
  local work; work=$(mktemp -d)
  cp "$scripts/$(dirname "$deck")"/* "$work"/
  np=$(( $(echo "$nw" | tr x "*") + 1 ))
  ( cd "$work" && timeout 1200 mpirun --oversubscribe -np $np /usr/bin/esysparticle "$(basename "$deck")" "$@" < /dev/null \
      > run.log 2>&1 ) || { echo "ESyS failed on $case ($layout):"; tail -20 "$work/run.log"; exit 1; }
  rm -rf "$out/$case/$layout"; mkdir -p "$out/$case/$layout"
  ( cd "$work" && for f in "$scripts/$(dirname "$deck")"/*; do rm -f "$(basename "$f")"; done && mv ./* "$out/$case/$layout/" )
  rm -rf "$work"
  echo "cd esys_scripts/$(dirname "$deck") && mpirun --oversubscribe -np $np esysparticle $(basename "$deck") $*" > "$out/$case/$layout/COMMAND"
}
grep -v '^#' "$here/cases.txt" | while read -r case deck a b extra; do
  [ -z "$case" ] && continue
  [ "$case" = perturb ] && continue
  if [ $# -gt 0 ] && [[ ! " $* " == *" $case "* ]]; then continue; fi
  echo "== $case"
  run_one "$case" "$deck" "$a" A $extra "$a"
  run_one "$case" "$deck" "$b" B $extra "$b"
  # optional P run: layout A on a perturbed input, for cases whose layouts agree bit for bit
  pert=$(awk -v c="$case" '$1 == "perturb" && $2 == c {print $3}' "$here/cases.txt")
  if [ -n "$pert" ]; then run_one "$case" "$deck" "$a" P $extra "$a" "$pert"; fi
  pline=""
  if [ -d "$out/$case/P" ]; then
    pline="- P: \`$(cat "$out/$case/P/COMMAND")\` — layout A with one input coordinate changed in its last written digit: ESyS's layouts agree bit for bit, so this measures how fast a difference below the printed precision grows (the chaos floor)"
  fi
  cat > "$out/$case/PROVENANCE.md" <<TXT
# $case
- Produced by: Debian package esys-particle $version (it reports itself as ESyS-Particle 2.3.4)
- Deck: esys_scripts/$deck $extra
- A: \`$(cat "$out/$case/A/COMMAND")\` — the reference outputs
- B: \`$(cat "$out/$case/B/COMMAND")\` — the same deck in another worker layout, to measure the chaos floor
$pline
- Date: $(date -u +%Y-%m-%d), machine: $(nproc) cores, $(uname -m)
- Regenerate: \`esys_scripts/reference/make_reference.sh $case\`
TXT
done
