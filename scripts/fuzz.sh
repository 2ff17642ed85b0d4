#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, address + undefined sanitizers, into build-fuzz/) and
# runs them: every target, or TARGET alone, for SECONDS each (default 60), one job, on a copy
# of its seed corpus (build-fuzz/fuzz-corpus/TARGET) so the committed corpus stays small.
# A crash, timeout or OOM stops the target and leaves the input as build-fuzz/fuzz-artifacts/
# TARGET/crash-*; put it in tests/fuzz/regressions/TARGET/ to keep it found.
#   usage: scripts/fuzz.sh [TARGET|all] [SECONDS] [RUNS] (scripts/fuzz.sh list: the targets)
# RUNS (optional) stops a target after that many executions, whichever of SECONDS and RUNS
# comes first. Each target's libFuzzer log is build-fuzz/fuzz-logs/TARGET.log, and a table
# (executions, exec/s, coverage, features, corpus, crashes/timeouts/OOMs found) is appended
# to build-fuzz/fuzz-summary.md.
# FUZZ_FLAGS adds libFuzzer flags, e.g. FUZZ_FLAGS="-fork=1 -ignore_crashes=1" to go on after
# a finding (each is still saved) and count crashes, timeouts and OOMs at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:-all}
seconds=${2:-60}
runs=${3:--1}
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
mkdir -p build-fuzz/fuzz-logs
summary=build-fuzz/fuzz-summary.md
if [[ ! -s $summary ]]; then
  echo "| target | executions | exec/s | seconds | coverage (edges) | features | corpus | crashes, timeouts, OOMs | exit |" >"$summary"
  echo "|---|---|---|---|---|---|---|---|---|" >>"$summary"
fi
for t in $targets; do
  corpus=build-fuzz/fuzz-corpus/$t
  artifacts=build-fuzz/fuzz-artifacts/$t
  log=build-fuzz/fuzz-logs/$t.log
  mkdir -p "$corpus" "$artifacts"
  cp -n tests/fuzz/corpus/$t/* "$corpus"/
  max_len=65536
  [[ $t == detector_* || $t == *_raw_image ]] && max_len=262144
  echo "fuzz.sh: $t for ${seconds} s or ${runs} runs" >&2
  findings_before=$(find "$artifacts" -type f | wc -l)
  rc=0
  started=$SECONDS
  build-fuzz/fuzz/fuzz_$t "$corpus" -max_total_time="$seconds" -runs="$runs" -timeout=10 \
    -rss_limit_mb=2048 -max_len=$max_len -print_final_stats=1 -artifact_prefix="$artifacts/" \
    ${FUZZ_FLAGS:-} >"$log" 2>&1 || rc=$?
  elapsed=$((SECONDS - started))
  [[ $rc -ne 0 ]] && status=1
  tail -n 30 "$log" >&2
  # libFuzzer's final statistics and its last status line ("#N DONE cov: C ft: F corp: K/…").
  stat() { sed -n "s/^stat::$1: *\([0-9]*\).*/\1/p" "$log" | tail -n 1; }
  last=$(grep -E '^#[0-9]+' "$log" | tail -n 1)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  corp=$(sed -n 's/.* corp: \([0-9]*\).*/\1/p' <<<"$last")
  findings=$(( $(find "$artifacts" -type f | wc -l) - findings_before ))
  echo "| $t | $(stat number_of_executed_units) | $(stat average_exec_per_sec) | $elapsed | ${cov:-?} | ${ft:-?} | ${corp:-?} | $findings | $rc |" >>"$summary"
done
echo "fuzz.sh: table in $summary" >&2
exit $status
