#!/usr/bin/env bash
# Installs what is missing, builds in Release and runs the whole test suite; then builds
# again with AddressSanitizer and UndefinedBehaviorSanitizer and runs the suite but its
# `long` tests under them (scripts/sanitize.sh), failing on any report.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j2
bash scripts/sanitize.sh
