#!/usr/bin/env bash
# Builds everything with AddressSanitizer and UndefinedBehaviorSanitizer (gcc, -O1, into
# build-asan/) and runs the test suite under them; any sanitizer report fails its test.
# Left out, to keep CI within its budget: the tests labelled `long` (the accuracy suite and
# the probe's 52 missions) and the long gtest suites matched by $long_gtests below (the
# paper-frame and pose accuracy suites, the full default-world missions and the baselines'
# and error sources' series of them, the chessboard grid-order suites): they run, on many more frames, the detector, renderer and mission code
# that the shorter tests run. `bash scripts/sanitize.sh --all` runs them too.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -g1" \
  -DAIRGROUND_SANITIZE=address,undefined >/dev/null
cmake --build build-asan
# halt_on_error with -fno-sanitize-recover: the first report ends the test as a failure.
# detect_leaks=0: ViSP, OpenCV and GLib keep static caches that LeakSanitizer reports.
export ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=0:strict_string_checks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
long_gtests='^(RobustDetectorOnPaperFrames|PoseAccuracy|ChessboardDetection)\.|^MissionRunner\.(MeetsTheAcceptance|GivesTheSame|RunsWithEachBaseline|TheEstimateErrorGrows)|^App\.TableOne'
exclude=(-LE long -E "$long_gtests")
[[ ${1:-} == --all ]] && exclude=()
ctest --test-dir build-asan --output-on-failure -j2 "${exclude[@]}"
