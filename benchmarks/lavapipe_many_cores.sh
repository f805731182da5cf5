#!/bin/sh
# The lavapipe throughput figures on a machine with many cores (the device
# machine: 16 cores, idle), against the native C++ loop on one thread and on
# all cores, on the same machine. Run from the repository root with:
#   .h100/  cgvk_throughput_bench and libbenchmark.so.1debian (docs/performance.md, "The H100")
#   .gl/    the Vulkan loader packages
#   .lvp/   lvp.tar.xz: Debian 12's lavapipe ICD and the libraries it needs, made here with
#           libs=$(ldd /usr/lib/x86_64-linux-gnu/libvulkan_lvp.so | awk '{print $3}' |
#                  grep -v -E 'libc.so|libm.so|libpthread|libgcc_s|libstdc')
#           tar -cJf .lvp/lvp.tar.xz -h /usr/lib/x86_64-linux-gnu/libvulkan_lvp.so \
#               /usr/share/vulkan/icd.d/lvp_icd.x86_64.json $libs
# Figures go to stdout and $OUT (default /tmp).
set -u
for f in .gl/*.deb; do dpkg -x "$f" /; done
mkdir -p /opt/lvp && tar -xJf .lvp/lvp.tar.xz -C /opt/lvp
sed "s#\"library_path\": \"#\"library_path\": \"/opt/lvp#" /opt/lvp/usr/share/vulkan/icd.d/lvp_icd.x86_64.json \
  >/opt/lvp/lvp_icd.json
ldconfig
export VK_DRIVER_FILES=/opt/lvp/lvp_icd.json
# The tarball holds the ICD under /usr/lib and the libraries ldd found under /lib.
export LD_LIBRARY_PATH=$PWD/.h100:/opt/lvp/usr/lib/x86_64-linux-gnu:/opt/lvp/lib/x86_64-linux-gnu
export CGVK_BENCH_SOURCE_DIR=$PWD
out=${OUT:-/tmp}
echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
# TWO_CORES=1: llvmpipe's two threads and the loops on two of the cores, as
# on a 2-core machine (LP_NUM_THREADS, taskset).
pin=
[ "${TWO_CORES:-0}" = 1 ] && export LP_NUM_THREADS=2 && pin="taskset -c 2,3"
for n in 1048576 16777216; do
  CGVK_BENCH_VERTICES=$n $pin .h100/cgvk_throughput_bench --benchmark_filter='BM_Batch/./0|BM_Native|BM_Copy|BM_GeneratedCode' \
    --benchmark_repetitions=3 --benchmark_report_aggregates_only=true 2>&1 | tee "$out/lavapipe_$n.txt"
done
