#!/usr/bin/env bash
# Installs the Debian 12 packages cgvk needs, only those missing.
# Usage: scripts/install-deps.sh   (as root, or with sudo available)
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config python3 python3-jsonschema
  glslang-dev glslang-tools spirv-tools spirv-headers libspirv-cross-c-shared-dev
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers
  libgtest-dev libbenchmark-dev llvm-14-tools clang-14 libclang-rt-14-dev
  nlohmann-json3-dev libpng-dev libassimp-dev assimp-testmodels libstb-dev zlib1g-dev
  retroarch retroarch-dev xvfb
  libepoxy-dev libegl-dev libgl1-mesa-dri freeglut3-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: every package is installed"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
