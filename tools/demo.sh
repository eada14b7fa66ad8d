#!/usr/bin/env bash
# The main job on the bundled default: fits the CC0 character's own skeleton (tests/data/Male_Casual) into its
# mesh with graphcvt-fit and writes out/result.json.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${GRAPHCVT_BUILD_DIR:-$root/build}"
"$root/tools/setup.sh"
"$root/tools/build.sh"
mkdir -p "$root/out"
"$build/bin/graphcvt-fit" "$root/tests/data/Male_Casual.obj" "$root/tests/data/Male_Casual.json" -o "$root/out/result.json"
echo "wrote $root/out/result.json"
