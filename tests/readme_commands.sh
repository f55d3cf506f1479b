#!/usr/bin/env bash
# Runs every `build/release/verletbox …` command of the README's ```sh blocks with the binary
# under test, in a scratch folder that sees the repository's scenes/. Each must exit 0.
# (```console blocks hold the benchmark commands: minutes long, and CLI-tested elsewhere.)
set -euo pipefail
readme="$1"; exe="$2"; repo="$(dirname "$readme")"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
ln -s "$repo/scenes" "$work/scenes"; ln -s "$repo/tests" "$work/tests"; mkdir -p "$work/out"
mkdir -p "$work/examples"; cp -r "$repo/examples/golden_test" "$work/examples/golden_test" # golden check writes beside it on a failure
# The README's scene files (a ```toml block whose first line is "# out/NAME.toml") are written
# where the commands after them read them: "Your first scene" is run as a reader runs it.
awk '/^```toml$/ { intoml = 1; file = ""; next } intoml && /^```$/ { intoml = 0; next }
     intoml && file == "" && /^# out\/[a-z_0-9]+\.toml$/ { file = substr($2, 1); next }
     intoml && file != "" { print > ("'"$work"'/" file) }' "$readme"
count=0
while IFS= read -r line; do
  cmd="${line%%#*}"                       # drop a trailing comment
  cmd="${cmd/build\/release\/verletbox/$exe}"
  echo "+ $cmd"
  (cd "$work" && eval "$cmd" >/dev/null)
  count=$((count + 1))
done < <(awk '/^```/ { insh = ($0 == "```sh"); next } insh && /^build\/release\/verletbox / { print }' "$readme")
(( count >= 4 )) || { echo "found only $count README commands"; exit 1; }
grep -q '^0.3,0,0,1.2,0,2$' "$work/out/exercise3.csv"   # the README's exercise 3 output
echo "readme: $count commands ran"
