#!/bin/bash
# usage: run.sh DIR DECK args...   (runs one ESyS job in DIR; NP env = mpirun -np (default 2 = 1 worker); TMO timeout)
d=$1; deck=$2; shift 2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$here/$d"; mkdir -p "$here/$d"; cd "$here/$d"; cp "$here/$deck" .
OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 timeout -s KILL ${TMO:-120} mpirun --oversubscribe -np ${NP:-2} esysparticle "$deck" "$@" > log.txt 2>&1
echo "$d rc=$?"
