#!/usr/bin/env bash
# The main job on a fresh Debian/Ubuntu machine with Rust: installs TetGen when it is
# missing, builds spdeshape and runs the one-subject pipeline on the bundled fsaverage5
# left hemisphere. Results go to target/demo/lh (or the folder given as the argument).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-target/demo/lh}"

if ! command -v tetgen >/dev/null 2>&1 && [ -z "${SPDESHAPE_TETGEN:-}" ]; then
  echo "TetGen is missing; installing Debian's tetgen package (AGPL-3.0, run as a separate program)"
  if [ "$(id -u)" = 0 ]; then
    apt-get update -qq && apt-get install -y -qq tetgen
  else
    sudo apt-get update -qq && sudo apt-get install -y -qq tetgen
  fi
fi

cargo build --release --quiet
./target/release/spdeshape subject \
  --pial tests/data/fsaverage5/pial_left.gii.gz \
  --white tests/data/fsaverage5/white_left.gii.gz \
  -o "$out"
echo
echo "Results are in $out:"
echo "  gm.vtu (gray-matter tet mesh), spectrum.tsv/.npy/.json, thickness.shape.gii,"
echo "  thickness.vtu, thfs.npy, thfs.vector.npy, siwks.npy, landmarks.tsv, saliency.vtu"
echo "  summary.json says what ran, how long each stage took, and every warning."
