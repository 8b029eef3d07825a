#!/usr/bin/env bash
# Installs every package Coif needs to build, test and run, from Debian 12 (bookworm).
# Idempotent: packages already present are skipped; run as root (or through sudo).
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  # windowing and Vulkan: loader, headers, Mesa lavapipe, validation layer, shader compilers
  libglfw3-dev libvulkan-dev vulkan-tools mesa-vulkan-drivers vulkan-validationlayers
  glslc glslang-tools
  # maths, geometry, imaging
  libglm-dev libopencv-dev libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  libopenmesh-dev libtinygltf-dev libopenimageio-dev openimageio-tools libopenexr-dev
  nlohmann-json3-dev libimgui-dev
  # command line parsing
  libcli11-dev libfmt-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # headless display, GUI automation, screenshots
  xvfb xdotool imagemagick x11-utils python3
  # the Blender add-on (src/blender) and its tests: Blender 3.4 runs them in batch mode
  blender python3-numpy
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# The glTF validator test runs the Khronos validator (npm package gltf-validator, pinned in
# tests/io/validator). Machines that already have node and npm from another packaging of Node.js
# keep theirs: Debian's npm package conflicts with those.
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  missing+=(nodejs npm)
fi

if ((${#missing[@]})); then
  echo "install-deps: installing ${#missing[@]} missing package(s): ${missing[*]}"
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "install-deps: all ${#PACKAGES[@]} packages already installed"
fi
