#!/usr/bin/env bash
# Fuzzes every loader: configures and builds build-fuzz/ (clang, ASan + UBSan, libFuzzer), gathers
# the seed corpora into build-fuzz/corpus/<harness>/ and runs each harness of fuzz/ for SECONDS
# (default 60) with its corpus and fuzz/dict/<harness>.dict. A crash, hang (> 10 s per input),
# memory blow-up (> 2048 MB), sanitizer report or exception other than stratagem::InputError is a
# finding: its input is kept in build-fuzz/findings/<harness>/ and the script exits 1.
#   scripts/fuzz.sh [SECONDS] [HARNESS...]     e.g. scripts/fuzz.sh 300 scene urdf
# Environment: FUZZ_JOBS (build parallelism, default 2).
set -uo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build-fuzz
seconds=${1:-60}
shift || true
all=(strategy scene robot_setup urdf trajectory execution demonstration segmenter)
harnesses=("$@")
((${#harnesses[@]} > 0)) || harnesses=("${all[@]}")

if [[ ! -f $build/build.ninja ]]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DSTRATAGEM_FUZZ=ON -DSTRATAGEM_BUILD_BENCH=OFF -DSTRATAGEM_PYTHON=OFF -DSTRATAGEM_VIEWER=OFF \
    >/dev/null || exit 2
fi
targets=()
for h in "${harnesses[@]}"; do targets+=("${h}_fuzzer"); done
ninja -C "$build" -j "${FUZZ_JOBS:-2}" "${targets[@]}" >/dev/null || {
  echo "fuzz: build failed (ninja -C $build ${targets[*]})" >&2
  exit 2
}
python3 "$root/fuzz/gather_corpus.py" "$build/corpus" || exit 2

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:abort_on_error=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
failed=0
for h in "${harnesses[@]}"; do
  findings=$build/findings/$h
  mkdir -p "$findings"
  log=$build/findings/$h.log
  before=$(find "$findings" -type f | wc -l)
  (cd "$findings" && "$build/fuzz/${h}_fuzzer" "$build/corpus/$h" -dict="$root/fuzz/dict/$h.dict" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$findings/" >"$log" 2>&1)
  rc=$?
  after=$(find "$findings" -type f | wc -l)
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)
  corpus=$(ls "$build/corpus/$h" | wc -l)
  if ((rc != 0 || after > before)); then
    failed=1
    what=$(grep -m1 -E 'FINDING|ERROR: (AddressSanitizer|libFuzzer)|runtime error|SUMMARY' "$log")
    echo "fuzz: $h FINDING after ${runs:-?} runs: ${what:-exit $rc} (input in $findings/, log $log)"
  else
    echo "fuzz: $h ok: ${seconds} s, ${runs:-?} runs, corpus $corpus, no finding"
  fi
done
exit $failed
