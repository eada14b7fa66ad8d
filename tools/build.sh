#!/usr/bin/env bash
# Configures and builds library, Python module, CLI, benchmarks and tests into build/ (or $GRAPHCVT_BUILD_DIR).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${GRAPHCVT_BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)"
