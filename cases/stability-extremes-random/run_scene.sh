#!/bin/sh
# Runs one scene of this case in its output folder, where the preparation scenes wrote their snapshots (a scene
# with [packing] kind = "snapshot" names its file relative to itself, so it is copied beside them first).
# Writes OUT/<scene>.csv, .h5 and OUT/<scene>.timing.json (wall times: in the case notes, never gated).
# Usage: run_scene.sh WETDEM SCENE.toml OUT
set -eu
wetdem=$1
scene=$2
out=$3
name=$(basename "$scene" .toml)
mkdir -p "$out"
cp "$scene" "$out/$name.toml"
exec "$wetdem" run "$out/$name.toml" --out "$out" --quiet --timing "$out/$name.timing.json"
