#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite (what CI runs: .ci/run).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh
build_dir=${DRILLSIM_BUILD_DIR:-build}
cd "$build_dir"
# Tests run two at a time on two cores: OpenMP threads that spin while waiting would starve the other
# test, so they sleep instead (libgomp reads this when a program starts).
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
ctest --output-on-failure -j "$(nproc)" --timeout 900
