#!/usr/bin/env bash
# The fuzz targets on a machine with many cores (docs/robustness.md, "Long
# runs"), such as the device machine: one libFuzzer process per core, the
# cores shared among the targets by weight. Three steps:
#
#   scripts/fuzz-many.sh pack           here, after scripts/fuzz.sh built the
#                                       targets: packs .fuzz.tar.xz with the
#                                       targets, the libraries they load but
#                                       glibc's, the dictionaries, the seeds and
#                                       the corpora kept in tests/fuzz/corpus
#   scripts/fuzz-many.sh run SECONDS    there, in the repository's root, with
#                                       .fuzz.tar.xz carried: fuzzes for SECONDS
#                                       and writes $OUT/found.tar.xz (the inputs
#                                       the runs added, and any crash) and
#                                       $OUT/log.txt (fuzz.sh's log lines)
#   scripts/fuzz-many.sh unpack DIR     here, with DIR the run's files: adds the
#                                       inputs to build-fuzz/fuzz/corpus/TARGET,
#                                       the crashes to build-fuzz/fuzz/artifacts,
#                                       the log lines to build-fuzz/fuzz/log.txt;
#                                       then `scripts/fuzz.sh merge` as usual
#
# CGVK_FUZZ_BUILD names the build folder (default build-fuzz);
# CGVK_FUZZ_WEIGHTS the cores per target, as `target=weight ...`.
set -uo pipefail
cd "$(dirname "$0")/.."
mode=${1:?usage: scripts/fuzz-many.sh pack|run SECONDS|unpack DIR}
build=${CGVK_FUZZ_BUILD:-build-fuzz}
targets=(compile preprocess_parse job capi_names preset effect)

if [[ $mode == pack ]]; then
  set -e
  rm -rf .fuzz && mkdir -p .fuzz/bin .fuzz/lib .fuzz/corpus
  for t in "${targets[@]}"; do
    [[ -x $build/bin/fuzz_$t ]] || { echo "fuzz-many.sh: $build/bin/fuzz_$t is missing: run scripts/fuzz.sh first" >&2; exit 2; }
    strip --strip-debug -o ".fuzz/bin/fuzz_$t" "$build/bin/fuzz_$t"
    cp -r "tests/fuzz/corpus/$t" ".fuzz/corpus/$t"
  done
  cp -r "$build/tests/fuzz/seeds" "$build/tests/fuzz/cg.dict" "$build/tests/fuzz/capi_names.dict" .fuzz/
  for f in .fuzz/bin/*; do ldd "$f" | awk '/=> \// {print $3}'; done | sort -u |
    grep -Ev '/(libc|libm|libdl|libpthread|librt|ld-linux[^/]*)\.so' | while read -r lib; do cp -L "$lib" .fuzz/lib/; done
  # The targets compile the project's programs by the absolute path of the
  # checkout they were built from.
  awk -F= '/^CMAKE_HOME_DIRECTORY/ {print $2}' "$build/CMakeCache.txt" > .fuzz/source_dir
  git -C "$(cat .fuzz/source_dir)" rev-parse --short HEAD > .fuzz/commit
  tar cJf .fuzz.tar.xz .fuzz
  echo "packed .fuzz.tar.xz: $(du -h .fuzz.tar.xz | cut -f1), targets of $(cat .fuzz/commit)"
  exit 0
fi

if [[ $mode == unpack ]]; then
  set -e
  from=${2:?usage: scripts/fuzz-many.sh unpack DIR}
  out=$build/fuzz
  tmp=$(mktemp -d)
  tar xJf "$from/found.tar.xz" -C "$tmp"
  for t in "${targets[@]}"; do
    mkdir -p "$out/corpus/$t" "$out/artifacts/$t"
    if [[ -d $tmp/found/new/$t ]]; then cp -n "$tmp/found/new/$t"/* "$out/corpus/$t/" 2>/dev/null || true; fi
    if [[ -d $tmp/found/artifacts/$t ]]; then cp -n "$tmp/found/artifacts/$t"/* "$out/artifacts/$t/" 2>/dev/null || true; fi
    echo "fuzz_$t: $(ls "$tmp/found/new/$t" 2>/dev/null | wc -l) inputs added, $(ls "$tmp/found/artifacts/$t" 2>/dev/null | wc -l) crashes"
  done
  cat "$from/log.txt" >> "$out/log.txt"
  rm -rf "$tmp"
  exit 0
fi

[[ $mode == run ]] || { echo "usage: scripts/fuzz-many.sh pack|run SECONDS|unpack DIR" >&2; exit 2; }
seconds=${2:?usage: scripts/fuzz-many.sh run SECONDS}
OUT=${OUT:?run it where \$OUT names the folder that comes back}
tar xJf .fuzz.tar.xz
F=$PWD/.fuzz
export LD_LIBRARY_PATH=$F/lib
src=$(cat "$F/source_dir")
if [[ $src != "$PWD" && ! -e $src ]]; then mkdir -p "$(dirname "$src")" && ln -s "$PWD" "$src"; fi
declare -A weight=([compile]=6 [preprocess_parse]=3 [job]=2 [capi_names]=3 [preset]=2 [effect]=2)
for w in ${CGVK_FUZZ_WEIGHTS:-}; do weight[${w%%=*}]=${w#*=}; done
cores=$(nproc) total=0
for t in "${targets[@]}"; do total=$((total + weight[$t])); done
work=$PWD/.fuzzrun
rm -rf "$work" && mkdir -p "$work/found/new" "$work/found/artifacts" "$work/logs"
start=$(date +%s)
pids=() n=0
for t in "${targets[@]}"; do
  procs=$((cores * weight[$t] / total))
  if [[ $procs -lt 1 ]]; then procs=1; fi
  new=$work/found/new/$t artifacts=$work/found/artifacts/$t
  mkdir -p "$new" "$artifacts"
  dict=$F/cg.dict
  if [[ $t == capi_names ]]; then dict=$F/capi_names.dict; fi
  for ((i = 0; i < procs; i++)); do
    # Every process of a target writes what it finds into one folder, which
    # the others reload; the kept corpus and the seeds are read only.
    # libFuzzer's time starts after the corpus is loaded, which takes a
    # minute or two for fuzz_compile: SIGINT (final figures still printed)
    # ends a process that runs past SECONDS + CGVK_FUZZ_GRACE.
    log=$work/logs/$t.$i.txt
    ( timeout -s INT $((seconds + ${CGVK_FUZZ_GRACE:-120})) "$F/bin/fuzz_$t" -max_total_time="$seconds" \
        -dict="$dict" -timeout=120 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
        -artifact_prefix="$artifacts/" -seed=$((start + n)) "$new" "$F/corpus/$t" "$F/seeds/$t" > "$log" 2>&1
      date +%s > "$log.end" ) &
    pids+=($!) n=$((n + 1))
  done
done
echo "$n processes on $cores cores for ${seconds}s, targets of $(cat "$F/commit")"
for p in "${pids[@]}"; do wait "$p"; done
# One line a process, as fuzz.sh writes them; a target's crashes are counted
# on its first line.
for t in "${targets[@]}"; do
  crashes=$(find "$work/found/artifacts/$t" -type f | wc -l)
  for log in "$work/logs/$t".*[0-9].txt; do
    execs=$(awk '/stat::number_of_executed_units/ {print $2}' "$log")
    echo "$(date -u +%FT%TZ) fuzz_$t seconds=$(($(cat "$log.end") - start)) execs=${execs:-0} artifacts=$crashes host=$cores-cores commit=$(cat "$F/commit")"
    crashes=0
  done
done > "$OUT/log.txt"
for t in "${targets[@]}"; do
  crashes=$(find "$work/found/artifacts/$t" -type f | wc -l)
  echo "fuzz_$t: $(ls "$work/found/new/$t" | wc -l) new inputs, $crashes crashes, $(cat "$work/logs/$t".*[0-9].txt | grep -c '^==[0-9]*==ERROR') sanitizer reports"
  grep -h -m3 -E 'ERROR|SUMMARY|deadly|timeout|out-of-memory' "$work/logs/$t".*[0-9].txt | head -6
done | tee "$OUT/summary.txt"
tar cJf "$OUT/found.tar.xz" -C "$work" found logs
