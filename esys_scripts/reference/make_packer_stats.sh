#!/bin/sh
# Regenerate reference_data/esys/geometry/packer_stats/ from the installed ESyS-Particle (Debian).
# One fresh /usr/bin/python3 process per file (one ESyS process at a time). Run from anywhere.
set -e
HERE=$(cd "$(dirname "$0")" && pwd)
GEN="/usr/bin/python3 $HERE/make_packer_stats.py"
for set in box4 circx flat2d sphere; do
  for seed in 1 2 3 4 5 6 7 8 9 10; do $GEN $set $seed; done
done
for seed in 1 2 3 4 5 6; do $GEN fine3 $seed; done
$GEN cubic 1
$GEN cubic2d 1
/usr/bin/python3 "$HERE/packer_stats.py"   # rewrites packer_stats/README.md tables
