#!/usr/bin/env bash
# The whole suite on a GPU machine (docs/testing.md, "On a GPU"): a bare
# machine with a Vulkan driver and nothing else, reached through the device
# tool. Two halves:
#
#   scripts/gpu-suite.sh pack        here, after a build: packs .gpu.tar.xz with
#                                    the binaries (stripped), every library they
#                                    load but glibc's and the Vulkan loader's,
#                                    lit and the tools the suite calls, and the
#                                    validation layer
#   scripts/gpu-suite.sh run         there, in the repository's root, with .gl
#                                    (the loader's packages, device README) and
#                                    .gpu.tar.xz carried: runs the conformance
#                                    suite and every C++ suite on CGVK_DEVICE
#                                    (default NVIDIA) and writes $OUT/summary.txt
#                                    and $OUT/conformance.txt
#
# A device call is then: carry [".gl", ".gpu.tar.xz"], command
# `bash scripts/gpu-suite.sh run`. The run is a recorded measurement, not CI.
set -uo pipefail
cd "$(dirname "$0")/.."
mode=${1:?usage: scripts/gpu-suite.sh pack|run}

if [[ $mode == pack ]]; then
  set -e
  build=${BUILD_DIR:-build}
  rm -rf .gpu && mkdir -p .gpu/bin .gpu/tools .gpu/lib .gpu/layer .gpu/modules
  bins=()  # every program of the build: the tools, the test binaries and the samples the tests run
  # (Not cgGL's test programs, which draw with OpenGL, nor the C API's
  # programs that only ctest runs: the run below runs the *_tests suites.)
  for t in "$build"/bin/*; do
    [[ -f $t && -x $t && $t != */cgvk_cggl_* && ($t != */cgvk_capi_* || $t == *_tests) ]] && bins+=("$(basename "$t")")
  done
  for b in "${bins[@]}"; do strip -o ".gpu/bin/$b" "$build/bin/$b"; done
  # The modules tests dlopen by their build path (build/lib: the RetroArch test core).
  for m in "$build"/lib/*.so; do [[ -f $m ]] && strip -o ".gpu/modules/$(basename "$m")" "$m"; done
  for t in FileCheck not; do cp "$(command -v "$t" || echo /usr/lib/llvm-14/bin/$t)" .gpu/tools/; done
  for t in spirv-val spirv-dis spirv-opt spirv-as glslangValidator; do cp "$(command -v "$t")" .gpu/tools/; done
  cp -r /usr/lib/llvm-14/build/utils/lit .gpu/tools/lit
  layer=$(ls /usr/lib/x86_64-linux-gnu/libVkLayer_khronos_validation.so)
  cp "$layer" .gpu/lib/
  sed "s|\"library_path\": *\"[^\"]*\"|\"library_path\": \"../lib/libVkLayer_khronos_validation.so\"|" \
    /usr/share/vulkan/explicit_layer.d/VkLayer_khronos_validation.json > .gpu/layer/VkLayer_khronos_validation.json
  # Every library the binaries and tools load, but glibc's and the loader's.
  for f in .gpu/bin/* .gpu/tools/FileCheck .gpu/tools/not .gpu/tools/spirv-val .gpu/tools/spirv-dis \
           .gpu/tools/spirv-opt .gpu/tools/spirv-as .gpu/tools/glslangValidator .gpu/lib/libVkLayer_khronos_validation.so; do
    { ldd "$f" 2>/dev/null || true; } | awk '/=> \// {print $3}'
  done | sort -u | grep -Ev '/(libc|libm|libdl|libpthread|librt|ld-linux[^/]*|libvulkan)\.so' |
    while read -r lib; do cp -L "$lib" .gpu/lib/; done
  # The tests find the sources by the checkout's absolute path.
  echo "$PWD" > .gpu/source_dir
  git rev-parse --short HEAD > .gpu/commit
  git diff --quiet HEAD -- compiler runtime tools || echo "(with uncommitted changes)" >> .gpu/commit
  tar cJf .gpu.tar.xz .gpu
  echo "packed .gpu.tar.xz: $(du -h .gpu.tar.xz | cut -f1), $(ls .gpu/bin | wc -l) binaries, $(ls .gpu/lib | wc -l) libraries"
  exit 0
fi

[[ $mode == run ]] || { echo "usage: scripts/gpu-suite.sh pack|run" >&2; exit 2; }
OUT=${OUT:?run it on the device machine, where \$OUT is set}
for f in .gl/*.deb; do dpkg -x "$f" /; done
ldconfig
tar xJf .gpu.tar.xz
G=$PWD/.gpu
export LD_LIBRARY_PATH=$G/lib PATH=$G/tools:$PATH VK_LAYER_PATH=$G/layer
export VK_DRIVER_FILES=${VK_DRIVER_FILES:-/usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json}
export __EGL_VENDOR_LIBRARY_FILENAMES=${__EGL_VENDOR_LIBRARY_FILENAMES:-/usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json}
export CGVK_DEVICE=${CGVK_DEVICE:-NVIDIA}
# The suite's paths name build/bin and the checkout's root as it was built.
mkdir -p build && rm -rf build/bin build/lib && ln -s "$G/bin" build/bin && ln -s "$G/modules" build/lib
src=$(cat "$G/source_dir")
if [[ $src != "$PWD" ]]; then mkdir -p "$(dirname "$src")" && ln -sfn "$PWD" "$src"; fi
summary=$OUT/summary.txt
{
  echo "binaries of: $(tr '\n' ' ' < "$G/commit")"
  nvidia-smi --query-gpu=name,driver_version --format=csv,noheader 2>/dev/null || echo "no nvidia-smi"
  echo "CGVK_DEVICE=$CGVK_DEVICE"
} > "$summary"
# CGVK_GPU_PARTS names the halves to run: conformance, cpp (default both).
parts=" ${CGVK_GPU_PARTS:-conformance cpp} "
if [[ $parts == *" conformance "* ]]; then
python3 tests/conformance/tools/run_suite.py --bin "$G/bin" --out "$OUT/conf" --lit "$G/tools/lit/lit.py" \
  --param FileCheck="$G/tools/FileCheck" --param not="$G/tools/not" --param spirv-val="$G/tools/spirv-val" \
  --param spirv-dis="$G/tools/spirv-dis" --param glslangValidator="$G/tools/glslangValidator" -j "$(nproc)" \
  > "$OUT/conformance.txt" 2>&1
echo "conformance: exit $?; $(grep -E '^ *(Passed|Failed|Unsupported|Expectedly Failed)' "$OUT/conformance.txt" | tr -s ' ' | tr '\n' ';')" >> "$summary"
grep -E '^(FAIL|XPASS|UNRESOLVED):' "$OUT/conformance.txt" >> "$summary"
fi
for t in "$G"/bin/cgvk_*_tests; do
  [[ $parts == *" cpp "* ]] || break
  name=$(basename "$t")
  # A suite that hangs on the device is stopped (CGVK_SUITE_TIMEOUT seconds,
  # 80 by default, so that the whole run fits one 10-minute device call),
  # and then run one test a process (CGVK_TEST_TIMEOUT seconds each, 10 by
  # default), which names every test that hangs and lets the rest finish.
  (cd tests && timeout "${CGVK_SUITE_TIMEOUT:-80}" "$t") > "$OUT/$name.txt" 2>&1
  status=$?
  echo "$name: exit $status; $(grep -E '^\[  (PASSED|FAILED)  \]' "$OUT/$name.txt" | head -2 | tr '\n' ' ')" >> "$summary"
  grep -E '^\[  FAILED  \] [A-Za-z]' "$OUT/$name.txt" | sort -u >> "$summary"
  if [[ $status == 124 ]]; then
    echo "  stopped in $(grep -E '^\[ RUN      \]' "$OUT/$name.txt" | tail -1 | sed 's/.*\] //'); one test a process:" >> "$summary"
    "$t" --gtest_list_tests | awk '/^[^ ]/ {suite=$1} /^  / {print suite $1}' > "$OUT/$name.list"
    while read -r test; do
      (cd tests && timeout "${CGVK_TEST_TIMEOUT:-10}" "$t" --gtest_filter="$test") > "$OUT/$name.one.txt" 2>&1
      case $? in
        0) ;;
        124) echo "  HANGS  $test" >> "$summary" ;;
        *) echo "  FAILS  $test" >> "$summary"; cat "$OUT/$name.one.txt" >> "$OUT/$name.txt" ;;
      esac
    done < "$OUT/$name.list"
    rm -f "$OUT/$name.one.txt" "$OUT/$name.list"  # the device tool brings back only a few files
  fi
done
rm -rf "$OUT/conf"
cat "$summary"
