#!/usr/bin/env bash
# Regenerates reference_data/esys/tutorial/: ESyS-Particle's own tutorial decks, rebuilt from the
# PDF Debian installs (extract_tutorial.py; the decks are ESyS's documentation and are not stored
# here), run unchanged by Debian's esys-particle. Kept: bingle_output.py's standard output,
# bingle_chk.py's checkpoints, the first 2001 rows of shearcell.py's three savers (the whole
# files are 21 MB; tests/tutorial.rs compares those rows) and slope_fail.py's particle file at
# t = 21000 (its last checkpoint before the two runs part; 1.1 MB).
# usage: esys_scripts/tutorial/make_tutorial_reference.sh   (needs esys-particle, poppler-utils)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
out="$root/reference_data/esys/tutorial"
pdf=/usr/share/doc/esys-particle/Doc/Tutorial/ESyS-Particle_Tutorial.pdf.gz
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
decks=$(mktemp -d)
python3 "$here/extract_tutorial.py" "$pdf" "$decks" bingle_output.py bingle_chk.py shearcell.py \
  slope_fail.py WallLoader.py ServoWallLoader.py > /dev/null
run() { # deck np -> a fresh folder with the deck (and the shear cell's loaders), run in ESyS
  local work; work=$(mktemp -d)
  cp "$decks/$1" "$work/"
  [ "$1" = shearcell.py ] && cp "$decks/WallLoader.py" "$decks/ServoWallLoader.py" "$work/"
  ( cd "$work" && timeout 1500 mpirun --oversubscribe -np "$2" /usr/bin/esysparticle "$1" \
      < /dev/null > stdout.txt 2> stderr.txt )
  echo "$work"
}
rm -rf "$out"; mkdir -p "$out/bingle_output" "$out/bingle_chk" "$out/shearcell" "$out/slope_fail"
w=$(run bingle_output.py 2); cp "$w/stdout.txt" "$out/bingle_output/"; rm -rf "$w"
w=$(run bingle_chk.py 2); cp "$w"/bingle_data_t=*.txt "$out/bingle_chk/"; rm -rf "$w"
w=$(run shearcell.py 3)
for f in ekin.dat out_Force.dat out_Position.dat; do head -n 2001 "$w/$f" > "$out/shearcell/$f"; done
rm -rf "$w"
w=$(run slope_fail.py 2); cp "$w/slope_data_t=21000_1.txt" "$out/slope_fail/"
rm -rf "$w" "$decks"
version=$(dpkg-query -W -f '${Version}' esys-particle)
cat > "$out/PROVENANCE.md" <<TXT
# ESyS's tutorial decks, run by ESyS
- Produced by: Debian package esys-particle $version (it reports itself as 2.3.4)
- Decks: rebuilt from $pdf by esys_scripts/tutorial/extract_tutorial.py (poppler $(pdftotext -v 2>&1 | head -1 | awk '{print $3}')), unchanged
- Runs: \`mpirun --oversubscribe -np N esysparticle DECK\` in a fresh folder, N = 2 for bingle_output.py, bingle_chk.py and slope_fail.py, 3 for shearcell.py (its mpiDimList [2,1,1])
- Kept: bingle_output/stdout.txt (standard output), bingle_chk/ (every checkpoint file), shearcell/ (the first 2001 rows of ekin.dat, out_Force.dat, out_Position.dat), slope_fail/ (the particle file of the checkpoint at t = 21000)
- Date: $(date -u +%Y-%m-%d), machine: $(nproc) cores, $(uname -m)
- Regenerate: \`esys_scripts/tutorial/make_tutorial_reference.sh\`
TXT
