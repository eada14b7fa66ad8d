#!/usr/bin/env bash
# Every test: installs what is missing, builds, runs ctest (GoogleTest, pytest for the module and CLI, Blender).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${GRAPHCVT_BUILD_DIR:-$root/build}"
"$root/tools/setup.sh"
"$root/tools/build.sh"
cd "$build"
ctest --output-on-failure -j1 "$@"
