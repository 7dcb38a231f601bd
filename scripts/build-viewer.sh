#!/usr/bin/env bash
# Rebuilds crates/render/assets/viewer.js, the viewer's script (viewer/src/main.js with
# three.js, both bundled and minified by esbuild), from the npm registry at the versions
# viewer/package-lock.json pins, and copies three.js's licence beside it. The bundle is
# committed, so building spdeshape needs neither Node nor the network; run this after
# changing viewer/src or the pinned versions.
#
# `--check` (what CI runs) builds into a temporary file instead and fails unless it equals
# the committed bundle byte for byte: the bundle is what viewer/src and the lockfile make.
set -euo pipefail
cd "$(dirname "$0")/../viewer"
npm ci --no-audit --no-fund --loglevel=error
build() {
  ./node_modules/.bin/esbuild src/main.js --bundle --minify --format=iife --target=es2020 \
    --legal-comments=eof --log-level=warning --outfile="$1"
}
if [ "${1:-}" = "--check" ]; then
  out=$(mktemp)
  trap 'rm -f "$out"' EXIT
  build "$out"
  if ! cmp -s "$out" ../crates/render/assets/viewer.js; then
    echo "crates/render/assets/viewer.js is not the bundle of viewer/src and viewer/package-lock.json: run scripts/build-viewer.sh and commit it" >&2
    exit 1
  fi
  echo "viewer bundle: reproduced from viewer/src and the lockfile"
  exit 0
fi
build ../crates/render/assets/viewer.js
cp node_modules/three/LICENSE ../crates/render/assets/THREE_LICENSE
node -p '"three " + JSON.parse(require("fs").readFileSync("node_modules/three/package.json")).version' > ../crates/render/assets/THREE_VERSION
ls -l ../crates/render/assets
