#!/usr/bin/env bash
# Rebuilds crates/render/assets/viewer.js, the viewer's script (viewer/src/main.js with
# three.js, both bundled and minified by esbuild), from the npm registry at the versions
# viewer/package-lock.json pins, and copies three.js's licence beside it. The bundle is
# committed, so building spdeshape needs neither Node nor the network; run this after
# changing viewer/src or the pinned versions.
set -euo pipefail
cd "$(dirname "$0")/../viewer"
npm ci --no-audit --no-fund
./node_modules/.bin/esbuild src/main.js --bundle --minify --format=iife --target=es2020 \
  --legal-comments=eof --outfile=../crates/render/assets/viewer.js
cp node_modules/three/LICENSE ../crates/render/assets/THREE_LICENSE
node -p '"three " + JSON.parse(require("fs").readFileSync("node_modules/three/package.json")).version' > ../crates/render/assets/THREE_VERSION
ls -l ../crates/render/assets
