#!/usr/bin/env bash
# The README's first command: install what is missing, build, and run the
# main job (the seed's lit key-frame program) on lavapipe.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j2
export VK_DRIVER_FILES=${VK_DRIVER_FILES:-/usr/share/vulkan/icd.d/lvp_icd.x86_64.json}
build/bin/cgvk-run samples/keyframe/C6E4v_litKeyFrame.cg -entry C6E4v_litKeyFrame \
  --job samples/keyframe/litKeyFrame.job.json
