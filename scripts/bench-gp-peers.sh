#!/usr/bin/env bash
# `spdeshape bench gp` and GPyTorch's deep GP on the same data, alternating, in one run
# (scripts/bench-gp-peers.py says how the GPyTorch model matches ours). Creates the virtual
# environment target/gpytorch on first use (torch from PyPI pulls its CUDA libraries, about
# 3 GB; torch imports and runs on the CPU with them).
#
#   cargo build --release
#   bash scripts/bench-gp-peers.sh --epochs 30 --runs 2
set -euo pipefail
cd "$(dirname "$0")/.."
epochs=30
runs=1
while [ $# -gt 0 ]; do
  case "$1" in
    --epochs) epochs="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    *) echo "unknown option $1 (--epochs N, --runs N)" >&2; exit 2 ;;
  esac
done
if [ ! -x target/gpytorch/bin/python ]; then
  python3 -m venv target/gpytorch
fi
target/gpytorch/bin/python -m pip install --quiet --disable-pip-version-check \
  numpy==2.4.6 torch==2.15.0 gpytorch==1.15.2
data=$(mktemp -d)
trap 'rm -rf "$data"' EXIT
bin=target/release/spdeshape
for r in $(seq 1 "$runs"); do
  echo "== run $r: spdeshape"
  "$bin" bench gp --epochs "$epochs" --write-data "$data"
  echo "== run $r: GPyTorch"
  target/gpytorch/bin/python -W ignore scripts/bench-gp-peers.py "$data" --epochs "$epochs"
done
