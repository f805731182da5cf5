#!/bin/sh
# Every figure of issue 8 in one table: builds the benchmarks (Release, in
# build-perf unless BUILD_DIR says otherwise), times cgc against
# glslangValidator as whole processes, then runs the Google Benchmark
# binaries on lavapipe. Usage: benchmarks/run.sh [REPEATS]   (default 5)
#
# CGVK_BENCH_VERTICES (default 1048576) sets the batch size; CGVK_DEVICE picks
# another Vulkan device. Medians of REPEATS runs; note the machine's load.
set -eu
cd "$(dirname "$0")/.."
root=$PWD
build=${BUILD_DIR:-$root/build-perf}
repeats=${1:-5}
export VK_DRIVER_FILES=${VK_DRIVER_FILES:-/usr/share/vulkan/icd.d/lvp_icd.x86_64.json}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCGVK_BUILD_BENCHMARKS=ON >/dev/null
cmake --build "$build" --target cgc cgvk_compile_bench cgvk_throughput_bench >/dev/null
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Whole process: wall and CPU time (medians, benchmarks/proc_time.py: /usr/bin/time
# counts in 10 ms steps, coarser than a cgc run) and peak RSS (/usr/bin/time),
# each writing a SPIR-V file.
runs=$((repeats * 8))
measure() {  # command... -> "wall_ms cpu_ms peak_kib"
  set -- $(python3 benchmarks/proc_time.py "$runs" "$@") $(/usr/bin/time -f %M "$@" 2>&1 >/dev/null | tail -1)
  echo "$@"
}
echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-44s %10s %10s %10s\n' "whole process (median of $runs)" "wall ms" "CPU ms" "peak MiB"
row() { printf '%-44s %10.2f %10.2f %10.1f\n' "$1" "$2" "$3" "$(echo "$4 / 1024" | bc -l)"; }
for p in C6E3v_keyFrame C6E4v_litKeyFrame; do
  f=samples/keyframe/$p.cg
  set -- $(measure "$build/bin/cgc" -profile spirvv -entry $p "$f" -o "$tmp/a.spv")
  row "cgc -profile spirvv $p" "$@"
  cgc_wall=$1 cgc_cpu=$2
  set -- $(measure "$(command -v glslangValidator)" -D -V -S vert -e $p "$f" -o "$tmp/b.spv")
  row "glslangValidator -D -V $p" "$@"
  printf '%-44s %10.3f %10.3f\n' "  ratio cgc / glslang" "$(echo "$cgc_wall / $1" | bc -l)" "$(echo "$cgc_cpu / $2" | bc -l)"
done

# In process, scaling, generated code, throughput, start-up and small runs.
"$build/bin/cgvk_compile_bench" --benchmark_repetitions="$repeats" --benchmark_report_aggregates_only=true \
  --benchmark_out="$tmp/compile.json" --benchmark_out_format=json >/dev/null 2>&1
"$build/bin/cgvk_throughput_bench" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_out="$tmp/throughput.json" --benchmark_out_format=json >/dev/null 2>"$tmp/device"
cat "$tmp/device"
python3 - "$tmp/compile.json" "$tmp/throughput.json" <<'PY'
import json, sys
rows = []
for f in sys.argv[1:]:
    for b in json.load(open(f))["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        name = b["run_name"].replace("/min_time:1.000", "").replace("/real_time", "")
        extra = []
        for k in ("vertices_per_s", "GB_per_s", "of_peak", "ns_per_line", "instructions", "function_instructions"):
            if k in b and b[k]:
                v = b[k]
                extra.append(f"{k}={v/1e6:.1f}M" if k == "vertices_per_s" else f"{k}={v:.3g}")
        rows.append((name, f"{b['real_time']:.3f} {b['time_unit']}", b.get("label", ""), " ".join(extra)))
w = max(len(r[0]) for r in rows)
for r in rows:
    print(f"{r[0]:<{w}}  {r[1]:>12}  {r[3]}  {r[2]}")
PY

# Generated code, counted: llvmpipe's JIT instructions a vertex for cgvk's and
# glslang's module (steady where the wall times above are not; needs valgrind).
if command -v valgrind >/dev/null && command -v callgrind_annotate >/dev/null; then
  echo "generated code, JIT instructions (benchmarks/jit_instructions.py):"
  python3 benchmarks/jit_instructions.py "$build/bin/cgvk_throughput_bench"
fi
