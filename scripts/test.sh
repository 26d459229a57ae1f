#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite (ctest).
#   scripts/test.sh                    Release build in build/, every test, then the file loaders'
#                                      and the temporal solver's tests under AddressSanitizer and
#                                      UndefinedBehaviorSanitizer (README's command; what CI runs)
#   scripts/test.sh --sanitize         both sanitizers on every test, in build-asan/ (the run
#                                      before each release: too long for CI)
#   scripts/test.sh --sanitize-loaders the sanitized part of the default run alone
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh

sanitized() {  # $@: the test targets to build (all when none)
  local flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
    -DSTRATAGEM_BUILD_BENCH=OFF -DSTRATAGEM_PYTHON=OFF -DCMAKE_CXX_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
  if (($# > 0)); then
    cmake --build build-asan -j "$(nproc)" --target "$@"
  else
    cmake --build build-asan -j "$(nproc)"
  fi
}

sanitizer_env=(ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
               UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1)

sanitized_loaders() {
  sanitized yaml_io_tests temporal_tests strategy_tests
  for suite in yaml_io temporal strategy; do
    env "${sanitizer_env[@]}" "build-asan/tests/$suite/${suite}_tests" --gtest_brief=1
  done
}

case "${1:-}" in
  --sanitize)
    sanitized
    env "${sanitizer_env[@]}" ctest --test-dir build-asan --output-on-failure -j "$(nproc)"
    ;;
  --sanitize-loaders)
    sanitized_loaders
    ;;
  "")
    scripts/build.sh
    ctest --test-dir build --output-on-failure -j "$(nproc)"
    sanitized_loaders
    ;;
  *)
    echo "usage: scripts/test.sh [--sanitize | --sanitize-loaders]" >&2
    exit 2
    ;;
esac
