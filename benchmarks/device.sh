#!/bin/bash
# The compile figures of docs/performance.md on an idle machine (the device
# machine: 16 cores, nothing else running), with binaries built here carried
# in .dev/: cgc (static, from build-perf), glslangValidator, cgvk_compile_bench,
# and the libstdc++ and libbenchmark they were linked with. Run from the
# repository root; figures go to stdout and $OUT (default /tmp).
#
#   mkdir -p .dev && cp build-perf/bin/cgc build-perf/bin/cgvk_compile_bench \
#     /usr/bin/glslangValidator /lib/x86_64-linux-gnu/libstdc++.so.6 \
#     /lib/x86_64-linux-gnu/libbenchmark.so.1debian .dev/
set -u
dev=${CGVK_DEV_DIR:-$PWD/.dev}
out=${OUT:-/tmp}
export LD_LIBRARY_PATH=$dev CGVK_BENCH_SOURCE_DIR=$PWD
runs=${RUNS:-100}
echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"

# Whole process, each writing a SPIR-V file: median wall and CPU (user +
# system of the process alone) milliseconds of $runs runs.
per_run() { python3 benchmarks/proc_time.py "$runs" "$@"; }
printf '%-40s %8s %8s\n' "whole process (median of $runs)" "wall ms" "CPU ms"
for p in C6E3v_keyFrame C6E4v_litKeyFrame; do
  f=samples/keyframe/$p.cg
  for opt in -O1 -O0; do
    printf '%-40s %s\n' "cgc $opt $p" "$(per_run "$dev/cgc" $opt -profile spirvv -entry $p "$f" -o "$out/a.spv")"
  done
  printf '%-40s %s\n' "glslangValidator -D -V $p" \
    "$(per_run "$dev/glslangValidator" -D -V -S vert -e $p "$f" -o "$out/b.spv")"
done | tee "$out/whole_process.txt"

# In process: cgvk::compile and glslang's library, with and without validation; scaling.
[ -x "$dev/cgvk_compile_bench" ] || exit 0
"$dev/cgvk_compile_bench" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_out="$out/compile.json" --benchmark_out_format=json 2>&1 | grep -E 'median|^Run|CPU' | tee "$out/compile.txt"
