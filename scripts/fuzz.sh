#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, address + undefined sanitizers, into build-fuzz/) and
# runs them: every target, or TARGET alone, for SECONDS each (default 60), one job, on a copy
# of its seed corpus (build-fuzz/fuzz-corpus/TARGET) so the committed corpus stays small.
# A crash, timeout or OOM stops the target and leaves the input as build-fuzz/fuzz-artifacts/
# TARGET/crash-*; put it in tests/fuzz/regressions/TARGET/ to keep it found.
#   usage: scripts/fuzz.sh [TARGET|all] [SECONDS]      (scripts/fuzz.sh list: the targets)
# FUZZ_FLAGS adds libFuzzer flags, e.g. FUZZ_FLAGS="-fork=1 -ignore_crashes=1" to go on after
# a finding (each is still saved) and count crashes, timeouts and OOMs at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:-all}
seconds=${2:-60}
# One seed folder per target (tests/fuzz/CMakeLists.txt lists the same names).
targets=$(ls tests/fuzz/corpus)
if [[ $target == list ]]; then echo "$targets"; exit 0; fi
if [[ $target != all ]]; then
  if [[ ! -d tests/fuzz/corpus/$target ]]; then
    echo "fuzz.sh: unknown target '$target' (scripts/fuzz.sh list)" >&2
    exit 2
  fi
  targets=$target
fi
bash scripts/install-deps.sh
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
  "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -gline-tables-only" -DAIRGROUND_FUZZ=ON >/dev/null
cmake --build build-fuzz --target $(printf 'fuzz_%s ' $targets)
# A report of either sanitizer ends the run with the input saved; leaks in ViSP's and
# OpenCV's static caches are not ours.
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=0:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
status=0
for t in $targets; do
  corpus=build-fuzz/fuzz-corpus/$t
  artifacts=build-fuzz/fuzz-artifacts/$t
  mkdir -p "$corpus" "$artifacts"
  cp -n tests/fuzz/corpus/$t/* "$corpus"/
  max_len=65536
  [[ $t == detector_* ]] && max_len=262144
  echo "fuzz.sh: $t for ${seconds} s" >&2
  build-fuzz/fuzz/fuzz_$t "$corpus" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -max_len=$max_len -print_final_stats=1 -artifact_prefix="$artifacts/" ${FUZZ_FLAGS:-} || status=1
done
exit $status
