#!/usr/bin/env bash
# TetGen against Gmsh's HXT and Delaunay meshers on gm-mesh's shells (fsaverage5 left,
# pycortex S1 left at 120k faces and at full resolution: scripts/fetch-data.sh), in one run;
# scripts/bench-mesher-peers.py says what is measured. Installs gmsh 4.15.2 from PyPI (its
# wheel ships the program and libgmsh; GPL, run as a separate process) with numpy and meshio
# into target/gmsh on first use.
#
#   cargo build --release
#   bash scripts/bench-mesher-peers.sh [--case S1-lh-120k]
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -x target/gmsh/bin/python ]; then
  python3 -m venv target/gmsh
fi
target/gmsh/bin/python -m pip install --quiet --disable-pip-version-check \
  gmsh==4.15.2 numpy==2.4.6 meshio==5.3.5
# The wheel's launcher runs `python` from the PATH: the environment's own must come first.
export PATH="$PWD/target/gmsh/bin:$PATH"
exec target/gmsh/bin/python scripts/bench-mesher-peers.py --gmsh "$PWD/target/gmsh/bin/gmsh" "$@"
