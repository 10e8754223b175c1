#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job on the shipped default scene.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
bash scripts/build.sh --target drillsim
scene=${1:-configs/scenes/quickstart.yaml}
[ -f "$scene" ] || scene=configs/scenes/ucs_carthage.yaml
./build/drillsim run "$scene"
