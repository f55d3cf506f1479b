#!/usr/bin/env bash
# Quick start, step 1: install the Debian packages, build verletbox (Release), and run the
# default scene. Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."

bash tools/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)"

mkdir -p out
./build/release/verletbox check scenes/chain.toml
./build/release/verletbox run scenes/chain.toml --state-csv out/chain.csv --summary-json out/chain.json
PYTHONPATH=build/release/python /usr/bin/python3 -c "import verletbox" # the Python module imports
echo "setup: built build/release/verletbox and the Python module (build/release/python); default scene state in out/chain.csv, summary in out/chain.json"
