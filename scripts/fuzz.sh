#!/usr/bin/env bash
# Runs the libFuzzer targets for a long while (docs/robustness.md).
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]
#
# SECONDS per target (default 3600); TARGETs among preprocess_parse, compile,
# job, capi_names, preset (default all, one after another). Builds them in build-fuzz with
# clang-14 (CGVK_FUZZ_BUILD names another folder, e.g. build-asan). Each
# target keeps its corpus in build-fuzz/fuzz/corpus/TARGET between runs,
# seeded from the project's own programs; crashes land in
# build-fuzz/fuzz/artifacts/TARGET. Every run appends its time and libFuzzer's
# final figures to build-fuzz/fuzz/log.txt, the record robustness.md totals.
# Two runs of this script at once may share the corpus folders (libFuzzer
# reloads them), which is how to use more than one core. Runs start from the
# corpus kept in the repository too (tests/fuzz/corpus/TARGET), and
#
#   scripts/fuzz.sh merge [TARGET...]
#
# minimizes that corpus with what the runs found (libFuzzer's -merge=1: the
# inputs that add coverage, smallest first) into tests/fuzz/corpus/TARGET,
# which the test suite replays (fuzz_corpus_TARGET).
set -euo pipefail
cd "$(dirname "$0")/.."
merge=0 seconds=0
if [[ ${1:-} == merge ]]; then
  merge=1
  shift
else
  seconds=${1:-3600}
  if [[ $# -gt 0 ]]; then shift; fi
fi
targets=("$@")
if [[ ${#targets[@]} -eq 0 ]]; then targets=(preprocess_parse compile job capi_names preset effect); fi
build=${CGVK_FUZZ_BUILD:-build-fuzz}

CC=clang-14 CXX=clang++-14 cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCGVK_FUZZ=ON >/dev/null
cmake --build "$build" -j2 --target "${targets[@]/#/fuzz_}"

out=$build/fuzz
made=$build/tests/fuzz   # seeds and dictionaries, made by tests/fuzz/CMakeLists.txt
for f in "$made/cg.dict" "$made/capi_names.dict" "$made/seeds"; do
  [[ -e $f ]] || { echo "fuzz.sh: $f is missing: configure $build with -DCGVK_FUZZ=ON" >&2; exit 2; }
done
log=$out/log.txt
status=0
if [[ $merge == 1 ]]; then
  for t in "${targets[@]}"; do
    kept=tests/fuzz/corpus/$t fresh=$out/merged-$t
    rm -rf "$fresh" && mkdir -p "$fresh" "$kept" "$out/corpus/$t"
    "$build/bin/fuzz_$t" -merge=1 -timeout="${CGVK_FUZZ_TIMEOUT:-120}" -rss_limit_mb=2048 -max_len=65536 \
      "$fresh" "$kept" "$out/corpus/$t" > "$out/merge-$t.txt" 2>&1
    rm -rf "$kept" && mv "$fresh" "$kept"
    echo "fuzz_$t: $(ls "$kept" | wc -l) inputs, $(du -sh "$kept" | cut -f1) in $kept"
  done
  exit 0
fi
for t in "${targets[@]}"; do
  corpus=$out/corpus/$t artifacts=$out/artifacts/$t
  mkdir -p "$corpus" "$artifacts"
  echo "== fuzz_$t for ${seconds}s; corpus $corpus"
  start=$(date +%s)
  set +e
  dict=$made/cg.dict
  if [[ $t == capi_names ]]; then dict=$made/capi_names.dict; fi
  "$build/bin/fuzz_$t" -max_total_time="$seconds" -dict="$dict" -timeout="${CGVK_FUZZ_TIMEOUT:-120}" -rss_limit_mb=2048 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="$artifacts/" \
    "$corpus" "$made/seeds/$t" $([[ -d tests/fuzz/corpus/$t ]] && echo "tests/fuzz/corpus/$t") 2>&1 | tee "$out/last-$t.txt" | grep -E '^#[0-9]+ +(DONE|INITED)|ERROR|SUMMARY|stat::'
  rc=${PIPESTATUS[0]}
  set -e
  end=$(date +%s)
  execs=$(awk '/stat::number_of_executed_units/ {print $2}' "$out/last-$t.txt")
  crashes=$(find "$artifacts" -type f | wc -l)
  if [[ $rc -ne 0 ]]; then status=1; fi
  echo "$(date -u +%FT%TZ) fuzz_$t seconds=$((end - start)) execs=$execs artifacts=$crashes" | tee -a "$log"
done
echo "== totals from $log"
awk '{split($3, s, "="); split($4, e, "="); secs[$2] += s[2]; execs[$2] += e[2]}
     END {for (t in secs) printf "%s: %d s, %d executions\n", t, secs[t], execs[t]}' "$log"
exit $status
