#!/usr/bin/env bash
# Regenerates reference_data/esys/restart/ with Debian's esys-particle: a two-phase case that
# make_reference.sh's one-run-per-layout format cannot express. Deck: esys_scripts/reference/restart.py.
#   A    restart.py full 1      uninterrupted run 0..N (writes the restart checkpoint rs17_t=N/2 and N)
#   B    restart.py full 2      the same in 2 workers (chaos floor)
#   P    restart.py perturb 1   every particle moved by 1e-18 m (chaos floor)
#   R    restart.py resume 1    loads A's rs17_t=N/2 (Precision=17), runs N/2..N
#   R12  restart.py resume12 1  loads rs12_t=N/2 (Precision=12) written by `restart.py full12 1`
#        (ESyS keeps only one restart checkpointer per deck; the full12 run is otherwise A bit for bit)
# usage: esys_scripts/reference/make_restart_reference.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
out="$root/reference_data/esys/restart"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
version=$(dpkg-query -W -f '${Version}' esys-particle 2>/dev/null || echo unknown)
N=6000; H=$((N / 2))
run_one() { # layout workers inputs-dir-or-"" deck-args...
  local layout=$1 nw=$2 inputs=$3; shift 3
  local work; work=$(mktemp -d)
  cp "$here/restart.py" "$work"/
  [ -n "$inputs" ] && cp "$inputs"/* "$work"/
  ( cd "$work" && timeout 600 mpirun --oversubscribe -np $((nw + 1)) /usr/bin/esysparticle restart.py "$@" < /dev/null \
      > run.log 2>&1 ) || { echo "ESyS failed on restart ($layout):"; tail -20 "$work/run.log"; exit 1; }
  rm -f "$work/restart.py"
  rm -rf "${out:?}/$layout"; mkdir -p "$out/$layout"
  mv "$work"/* "$out/$layout/"; rm -rf "$work"
  echo "cd esys_scripts/reference && mpirun --oversubscribe -np $((nw + 1)) esysparticle restart.py $*" > "$out/$layout/COMMAND"
}
mkdir -p "$out"
run_one A 1 "" full 1
run_one B 2 "" full 2
run_one P 1 "" perturb 1
tmp=$(mktemp -d); cp "$out"/A/rs17_t=${H}_* "$tmp"/
run_one R 1 "$tmp" resume 1; rm -rf "$tmp"
run_one full12 1 "" full12 1
tmp=$(mktemp -d); cp "$out"/full12/rs12_t=${H}_* "$tmp"/; rm -rf "${out:?}/full12"
run_one R12 1 "$tmp" resume12 1; rm -rf "$tmp"
cat > "$out/PROVENANCE.md" <<TXT
# restart
- Produced by: Debian package esys-particle $version (it reports itself as ESyS-Particle 2.3.4)
- Deck: esys_scripts/reference/restart.py (N = $N steps, restart checkpoint at $H)
- A: \`$(cat "$out/A/COMMAND")\` — the uninterrupted reference run (its rs17_t=$H files are R's input)
- B: \`$(cat "$out/B/COMMAND")\` — another worker layout (chaos floor)
- P: \`$(cat "$out/P/COMMAND")\` — every particle moved by 1e-18 m (chaos floor)
- R: \`$(cat "$out/R/COMMAND")\` — resumed from A's rs17_t=${H}_0.txt/_1.txt (Precision=17) copied beside the deck;
  the deck gives the header's version line a revision number before loadCheckPoint (so rs17_t=${H}_0.txt in R
  is the fixed copy). Its savers restart at step $H: row 0 / file .0 of R = row $((H / 100)) / file .$((H / 1000)) of A
  (every-100 series / every-1000 files); its rows at $H have 0 in interaction and wall fields (no step computed yet).
- R12: \`$(cat "$out/R12/COMMAND")\` — the same from rs12_t=${H} (Precision=12), written by
  \`restart.py full12 1\` (identical to A otherwise; the rs12 input files are kept in R12)
- Date: $(date -u +%Y-%m-%d), machine: $(nproc) cores, $(uname -m)
- Regenerate: \`esys_scripts/reference/make_restart_reference.sh\`
TXT
echo "written $out"
