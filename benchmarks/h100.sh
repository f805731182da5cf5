#!/bin/sh
# The H100 figures (docs/performance.md), run on the device machine from the
# repository root with the binaries built here carried in .h100/ and the
# Vulkan loader packages in .gl/ (see docs/performance.md, "The H100").
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done
ldconfig
export VK_DRIVER_FILES=/usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json
export __EGL_VENDOR_LIBRARY_FILENAMES=/usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json
export LD_LIBRARY_PATH=$PWD/.h100 CGVK_BENCH_SOURCE_DIR=$PWD CGVK_DEVICE=${CGVK_DEVICE:-NVIDIA}
# The H100's HBM3 bandwidth (issue 8's bound): the benchmarks print of_peak, GB_per_s over it.
export CGVK_BENCH_PEAK_GB_PER_S=${CGVK_BENCH_PEAK_GB_PER_S:-3350}
out=${OUT:-/tmp}
nvidia-smi --query-gpu=name,memory.total,clocks.sm,clocks.mem --format=csv | tee "$out/gpu.txt"
nproc
for n in 16777216 67108864; do
  # BM_BatchShape: the CPU shape (4 vertices an invocation, 64-bit stores) against the GPU's own.
  filter='BM_Batch/./0|BM_BatchShape/./4/1|BM_Copy'  # at 64M BM_GeneratedCode and BM_RunAndRead read GiBs back: seconds each
  [ "$n" = 16777216 ] && filter='BM_Batch|BM_BatchShape|BM_RunAndRead|BM_Copy|BM_GeneratedCode|BM_Native|BM_Create|BM_SmallRun|BM_EmptyRun'
  CGVK_BENCH_VERTICES=$n .h100/cgvk_throughput_bench --benchmark_filter="$filter" --benchmark_repetitions=3 \
    --benchmark_report_aggregates_only=true --benchmark_out="$out/h100_$n.json" --benchmark_out_format=json 2>&1 |
    tee "$out/h100_$n.txt"
done
# At 16M: each run's time on the device alone (timestamps), and the runs with
# their ends polled for instead of slept on: how much of a run is the submit
# and the wake-up.
for knob in CGVK_BENCH_DEVICE_TIME=1 CGVK_BENCH_SPIN_US=2000; do
  env "$knob" CGVK_BENCH_VERTICES=16777216 .h100/cgvk_throughput_bench --benchmark_filter='BM_Batch/./0|BM_Copy|BM_EmptyRun' \
    --benchmark_repetitions=3 --benchmark_report_aggregates_only=true 2>&1 | tee "$out/h100_${knob%%=*}.txt"
done
