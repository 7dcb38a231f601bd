#!/usr/bin/env bash
# The eigensolver against LaPy and libigl + CHOLMOD + ARPACK on the same meshes, in one
# run (scripts/bench-spectrum-peers.py says what each route does). Creates the peers'
# virtual environment in target/peers on first use; CHOLMOD's headers come from Debian
# (`apt-get install libsuitesparse-dev`), scikit-sparse builds against them (0.4.16: 0.5
# needs SuiteSparse 7, Debian 12 has 5.12).
#
#   cargo build --release
#   bash scripts/bench-spectrum-peers.sh --cube 52 --mesh bench-data/pycortex_S1/lh.gm120k.vtu --runs 3
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -e /usr/include/suitesparse/cholmod.h ]; then
  echo "CHOLMOD's headers are missing: apt-get install libsuitesparse-dev" >&2
  exit 1
fi
if [ ! -x target/peers/bin/python ]; then
  python3 -m venv target/peers
fi
target/peers/bin/python -m pip install --quiet --disable-pip-version-check \
  numpy==2.4.6 scipy==1.17.1 meshio==5.3.5 lapy==1.7.0 libigl==2.6.3 scikit-sparse==0.4.16 cholespy==2.2.0
exec target/peers/bin/python scripts/bench-spectrum-peers.py "$@"
