#!/usr/bin/env bash
# Runs every `build/release/verletbox …` command of the README's ```sh blocks with the binary
# under test, in a scratch folder that sees the repository's scenes/. Each must exit 0.
# (```console blocks hold the benchmark commands: minutes long, and CLI-tested elsewhere.)
set -euo pipefail
readme="$1"; exe="$2"; repo="$(dirname "$readme")"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
ln -s "$repo/scenes" "$work/scenes"; ln -s "$repo/tests" "$work/tests"; mkdir -p "$work/out"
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
# "Your first scene": the video holds every frame the run wrote (ffprobe decodes it), and the
# golden test passed against the reference its `golden update` wrote.
if command -v ffprobe >/dev/null; then
  frames=$(ls "$work/out/first_frames" | wc -l)
  decoded=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$work/out/first.mp4")
  [[ "$decoded" == "$frames" ]] || { echo "out/first.mp4: $decoded frames, out/first_frames: $frames"; exit 1; }
fi
grep -q 'failures="0"' "$work/out/golden.xml"
echo "readme: $count commands ran"
