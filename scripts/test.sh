#!/usr/bin/env bash
# The README's second command: install what is missing, build, and run the
# whole test suite (unit, runtime on lavapipe, conformance). .ci/run calls it.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j2
ctest --test-dir build -j2 --output-on-failure --timeout 600
