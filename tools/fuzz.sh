#!/usr/bin/env bash
# Fuzz the scene loader, the engine behind it and the PNG path with libFuzzer (clang, ASan +
# UBSan, toml++ built from its headers). Usage: tools/fuzz.sh [SECONDS]   (default 60 per harness)
# First replays fuzz/regressions/ (every past finding must stay fixed), then fuzzes each
# harness for SECONDS from the seeds (shipped scenes, fuzz/seeds/, the golden images). A
# finding is written to build/fuzz/findings/ and makes the script fail.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j"$(nproc)"

bin=build/fuzz
mkdir -p "$bin/findings"
declare -A seeds=([fuzz_scene]="scenes fuzz/seeds/scene" [fuzz_step]="scenes fuzz/seeds/scene"
                  [fuzz_png]="tests/golden fuzz/seeds/png")
declare -A dict_ext=([fuzz_scene]="toml" [fuzz_step]="toml" [fuzz_png]="png")
status=0
for harness in fuzz_scene fuzz_step fuzz_png; do
  corpus="$bin/corpus/$harness"
  mkdir -p "$corpus"
  for dir in ${seeds[$harness]}; do cp -n "$dir"/*."${dict_ext[$harness]}" "$corpus"/ 2>/dev/null || true; done
  regressions=(fuzz/regressions/"$harness"-*)
  if [[ -e "${regressions[0]}" ]]; then
    echo "== $harness: replaying ${#regressions[@]} regression input(s)"
    "$bin/$harness" -runs=1 "${regressions[@]}" 2>&1 | grep -E "^Executed|ERROR|SUMMARY" | sed "s/^/  /"
    [[ ${PIPESTATUS[0]} -eq 0 ]] || { echo "fuzz: a past finding of $harness is back"; status=1; }
  fi
  echo "== $harness: fuzzing for $seconds s"
  log="$bin/$harness.log"
  if ! "$bin/$harness" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=4096 -max_len=65536 \
       -artifact_prefix="$bin/findings/$harness-" -print_final_stats=1 "$corpus" >"$log" 2>&1; then
    echo "fuzz: $harness found a problem; see $log and $bin/findings/"
    tail -n 40 "$log"
    status=1
  fi
  grep -E "^stat::(number_of_executed_units|peak_rss_mb)|Done [0-9]+ runs" "$log" | sed "s/^/  $harness: /" || true
  grep -E "^#[0-9]+" "$log" | tail -n 1 | sed "s/^/  $harness: /" || true
done
exit $status
