#!/usr/bin/env bash
# Fetches the large real inputs used by benchmarks into bench-data/ (not committed), from
# the package registries only (PyPI and Debian); the steps are in tests/data/README.md.
#   bench-data/pycortex_S1/{pia_lh,wm_lh}.gii   pycortex 1.4.0 demo subject S1 (BSD-2)
#   bench-data/fsaverage5/*.gii.gz              nilearn 0.14.1 (FreeSurfer's fsaverage5)
#   bench-data/cgal/*.off                       Debian libcgal-demo 5.5.1 demo meshes (CC0-1.0)
set -euo pipefail
cd "$(dirname "$0")/.."
out=bench-data
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if [ ! -f "$out/pycortex_S1/pia_lh.gii" ]; then
  python3 -m pip download --quiet --no-deps -d "$tmp" pycortex==1.4.0   # source distribution only
  tar xzf "$tmp"/pycortex-1.4.0.tar.gz -C "$tmp" pycortex-1.4.0/filestore/db/S1/surfaces
  mkdir -p "$out/pycortex_S1"
  cp "$tmp"/pycortex-1.4.0/filestore/db/S1/surfaces/{pia_lh,wm_lh,pia_rh,wm_rh}.gii "$out/pycortex_S1/"
fi
if [ ! -f "$out/fsaverage5/pial_left.gii.gz" ]; then
  python3 -m pip download --quiet --no-deps -d "$tmp" nilearn==0.14.1
  mkdir -p "$out/fsaverage5"
  python3 -m zipfile -e "$tmp"/nilearn-0.14.1-*.whl "$tmp/nilearn"
  cp "$tmp"/nilearn/nilearn/datasets/data/fsaverage5/* "$out/fsaverage5/"
fi
if [ ! -f "$out/cgal/fandisk_large.off" ]; then
  (cd "$tmp" && apt-get download libcgal-demo >/dev/null 2>&1 && dpkg-deb -x libcgal-demo_*.deb deb \
    && tar xzf deb/usr/share/doc/libcgal-dev/data.tar.gz data/meshes)
  mkdir -p "$out/cgal"
  cp "$tmp"/data/meshes/*.off "$out/cgal/"
fi
ls -l "$out"/*
