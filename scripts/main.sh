#!/usr/bin/env bash
# Installs what is missing, builds in Release and runs the main job: the cooperative
# mission in the simulated twin on the default world (mission/worlds/default.yaml),
# written to out/mission/ (summary.json, CSV logs, plots, report.html).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/airground mission --out out/mission
