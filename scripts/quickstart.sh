#!/usr/bin/env bash
# The README's first command: install what is missing, build, and run the
# main job (the seed's lit key-frame program animating a Quake 2 model) on lavapipe.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j2
export VK_DRIVER_FILES=${VK_DRIVER_FILES:-/usr/share/vulkan/icd.d/lvp_icd.x86_64.json}
# The main job: faerie.md2 running, key frames blended on the device (docs/samples.md).
build/bin/cgvk_keyframe --model /usr/share/assimp/models/MD2/faerie.md2 --sequence run --out build/keyframe-out
