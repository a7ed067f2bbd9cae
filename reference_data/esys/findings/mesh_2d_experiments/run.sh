#!/usr/bin/env bash
# usage: run.sh NP deck.py args...   (runs in the current directory, 60 s timeout)
np=$1; shift
OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 timeout ${TMO:-60} mpirun --oversubscribe -np $np /usr/bin/esysparticle "$@" < /dev/null
echo "rc=$?"
