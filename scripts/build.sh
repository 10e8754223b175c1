#!/usr/bin/env bash
# Configures and builds drillsim (Release) into build/ (or $DRILLSIM_BUILD_DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${DRILLSIM_BUILD_DIR:-build}
jobs=${DRILLSIM_JOBS:-$(nproc)}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build_dir" -j "$jobs" "$@"
