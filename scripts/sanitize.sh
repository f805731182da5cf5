#!/usr/bin/env bash
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer (with
# LeakSanitizer) in build-asan; docs/robustness.md.
#
#   scripts/sanitize.sh             everything: unit, runtime on lavapipe, and with
#                                   clang-14 the fuzz targets' regressions and smoke runs
#   scripts/sanitize.sh --ci        what .ci/run runs: the compiler's unit tests and
#                                   the fuzz tests (no runtime tests: see robustness.md)
#   scripts/sanitize.sh -R Limits   other arguments go to ctest
#
# With clang-14 the build also has the fuzz targets (CGVK_FUZZ, which implies
# CGVK_SANITIZE); with GCC only CGVK_SANITIZE. CGVK_ASAN_BUILD names another folder.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${CGVK_ASAN_BUILD:-build-asan}
targets=()
ctest_args=()
if [[ ${1:-} == --ci ]]; then
  shift
  targets=(--target cgvk_unit_tests)
  ctest_args=(-L 'unit|fuzz')
fi

fuzz=OFF
if command -v clang++-14 >/dev/null; then
  export CC=clang-14 CXX=clang++-14
  fuzz=ON
  if [[ ${#targets[@]} -gt 0 ]]; then targets+=(fuzz_preprocess_parse fuzz_compile fuzz_job fuzz_capi_names fuzz_preset fuzz_effect); fi
fi
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCGVK_SANITIZE=ON -DCGVK_FUZZ=$fuzz >/dev/null
cmake --build "$build" -j2 "${targets[@]}"

# Leaks in third-party libraries the runtime loads (the Vulkan loader, Mesa,
# LLVM) are suppressed by name; ours never are (cmake/lsan.supp).
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/cmake/lsan.supp:print_suppressions=0}
ctest --test-dir "$build" -j2 --output-on-failure --timeout 900 "${ctest_args[@]}" "$@"
