#!/usr/bin/env bash
# The main job on the bundled default, headless: installs what is missing, builds, fits Rigify's basic human
# metarig into the bundled CC0 character (tests/data/Male_Casual.fbx) with the add-on inside Blender, generates the
# rig and weights the mesh to it, and writes out/fitted.blend, out/report.json, out/fitted.png and out/weights.png.
# Also fits the character's own skeleton with the command line tool into out/result.json.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${GRAPHCVT_BUILD_DIR:-$root/build}"
"$root/tools/setup.sh"
"$root/tools/build.sh"
mkdir -p "$root/out"
"$build/bin/graphcvt-fit" "$root/tests/data/Male_Casual.obj" "$root/tests/data/Male_Casual.json" -o "$root/out/result.json"
blender --background --factory-startup --python "$root/tools/demo.py" -- --build-dir "$build" --out "$root/out"
echo "wrote $root/out/fitted.blend, $root/out/report.json, $root/out/fitted.png, $root/out/weights.png and $root/out/result.json"
