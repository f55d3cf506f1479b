#!/usr/bin/env bash
# Quick start, step 2: the whole test suite, twice: an optimised build with warnings as errors,
# then under AddressSanitizer + UndefinedBehaviorSanitizer; then the installed package used by
# an outside project (examples/golden_test); then the fuzz harnesses (60 s each, past findings
# replayed first).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"

for preset in ci asan; do
  echo "== test: preset $preset"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j"$jobs"
  ctest --preset "$preset" -j"$jobs"
done

echo "== test: the installed package (cmake --install, then examples/golden_test built against it)"
prefix="$(mktemp -d)"
outside="$(mktemp -d)"
trap 'rm -rf "$prefix" "$outside"' EXIT
cmake --install build/ci --prefix "$prefix" >/dev/null
cmake -S examples/golden_test -B "$outside" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$outside" -j"$jobs"
ctest --test-dir "$outside" --output-on-failure
# The installed Python module imports from where cmake --install put it, and runs.
PYTHONPATH="$prefix/lib/python3/dist-packages" /usr/bin/python3 -c \
  "import verletbox as vb; w = vb.World(vb.load_scene('scenes/drop.toml')); w.step(10); print('installed module:', w.state_hash())"

echo "== test: fuzz (tools/fuzz.sh 60)"
bash tools/fuzz.sh 60
