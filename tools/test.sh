#!/usr/bin/env bash
# Quick start, step 2: the whole test suite, twice: an optimised build with warnings as errors,
# then under AddressSanitizer + UndefinedBehaviorSanitizer; then the fuzz harnesses (60 s each,
# past findings replayed first).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"

for preset in ci asan; do
  echo "== test: preset $preset"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j"$jobs"
  ctest --preset "$preset" -j"$jobs"
done

echo "== test: fuzz (tools/fuzz.sh 60)"
bash tools/fuzz.sh 60
