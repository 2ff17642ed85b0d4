#!/usr/bin/env bash
# Installs what is missing, builds in Release and runs the main job: until the mission
# lands, the robust detector on the demo frame the build renders (build/demo/frame.png).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/airground detect build/demo/frame.png --camera build/demo/camera.xml --marker-size 0.1
