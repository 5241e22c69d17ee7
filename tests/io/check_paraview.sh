#!/usr/bin/env bash
# ParaView itself opens what `wetdem run --vtk` writes (issue #18): the series <scene>-particles.hdf.series and
# one step's <scene>-bridges-NNNN.hdf, by their extensions alone (no reader picked), with the suctions of the
# curve as the time values. Skipped (exit 77) where pvpython is absent (Debian 12: apt-get install paraview).
# usage: check_paraview.sh WETDEM SCENE OUTDIR PARTICLES BRIDGES
set -euo pipefail
if ! command -v pvpython >/dev/null; then
  echo "SKIP: pvpython not found (Debian package paraview; ParaView 5.11 on Debian 12)"
  exit 77
fi
wetdem=$1 scene=$2 out=$3 particles=$4 bridges=$5
rm -rf "$out" && mkdir -p "$out"
"$wetdem" run "$scene" --out "$out" --vtk --quiet >/dev/null
name=$(basename "$scene" .toml)
exec pvpython --force-offscreen-rendering "$(dirname "$0")/check_paraview.py" "$out" "$name" "$particles" "$bridges"
