#!/usr/bin/env bash
# The fast tests (core, scoring, scenarios, and the parser fuzzing) once more, built with
# AddressSanitizer and UndefinedBehaviorSanitizer in build-asan/ (docs/hostile-input.md). The first
# sanitizer report fails the run. Part of the README's test command.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-asan -DWRFT_SANITIZE=address,undefined -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
cmake --build build-asan -j"$(nproc)" --target core_test scoring_test scenarios_test fuzz_test
for t in core_test scoring_test scenarios_test fuzz_test; do
  echo "== $t under address,undefined sanitizers"
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 "build-asan/tests/$t" --gtest_brief=1
done
echo "sanitized tests passed"
