#!/usr/bin/env bash
# Makes reference_data/esys/{thermal,thermal_elastic}/{A,B}/ exactly as esys_scripts/reference/make_reference.sh would for
# the cases.txt rows
#   thermal          reference/thermal.py  1 2  RotThermalFriction
#   thermal_elastic  reference/thermal.py  1 2  RotThermalElastic
# (a copy of its run_one logic, because that script and cases.txt were not to be edited by this helper).
set -euo pipefail
root=$(cd "$(dirname "$0")/../../../.." && pwd)
scripts="$root/esys_scripts"; out="$root/reference_data/esys"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
version=$(dpkg-query -W -f '${Version}' esys-particle 2>/dev/null || echo unknown)
run_one() { # case deck workers dir deck-args...
  local case=$1 deck=$2 nw=$3 layout=$4; shift 4
  local work; work=$(mktemp -d)
  cp "$scripts/$(dirname "$deck")"/* "$work"/
  np=$(( $(echo "$nw" | tr x "*") + 1 ))
  ( cd "$work" && timeout -s KILL 600 mpirun --oversubscribe -np $np /usr/bin/esysparticle "$(basename "$deck")" "$@" < /dev/null \
      > run.log 2>&1 ) || { echo "ESyS failed on $case ($layout):"; tail -20 "$work/run.log"; exit 1; }
  rm -rf "$out/$case/$layout"; mkdir -p "$out/$case/$layout"
  ( cd "$work" && for f in "$scripts/$(dirname "$deck")"/*; do rm -f "$(basename "$f")"; done && mv ./* "$out/$case/$layout/" )
  rm -rf "$work"
  echo "cd esys_scripts/$(dirname "$deck") && mpirun --oversubscribe -np $np esysparticle $(basename "$deck") $*" > "$out/$case/$layout/COMMAND"
}
for spec in "thermal RotThermalFriction" "thermal_elastic RotThermalElastic"; do
  set -- $spec; case=$1; extra=$2
  echo "== $case"
  run_one "$case" reference/thermal.py 1 A $extra 1
  run_one "$case" reference/thermal.py 2 B $extra 2
  cat > "$out/$case/PROVENANCE.md" <<TXT
# $case
- Produced by: Debian package esys-particle $version (it reports itself as ESyS-Particle 2.3.4)
- Deck: esys_scripts/reference/thermal.py $extra
- A: \`$(cat "$out/$case/A/COMMAND")\` — the reference outputs
- B: \`$(cat "$out/$case/B/COMMAND")\` — the same deck in another worker layout, to measure the chaos floor

- Date: $(date -u +%Y-%m-%d), machine: $(nproc) cores, $(uname -m)
- Regenerate: \`esys_scripts/reference/make_reference.sh $case\` (once the cases.txt row exists; until then
  \`reference_data/esys/findings/thermal/make_thermal_reference.sh\`, which made these files)
TXT
done
