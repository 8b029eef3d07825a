#!/usr/bin/env bash
# The render benchmark on an NVIDIA GPU, when the machine has one (issue 15, item 5).
# Builds coif_bench_render in a build folder of its own (Release) and runs the full-quality
# frames, both raster paths in the same run, on the first NVIDIA Vulkan device; prints the
# medians. Without an NVIDIA GPU (no nvidia-smi, or no NVIDIA Vulkan ICD) it says so and exits
# 0: nothing else depends on it.
#   bash tests/bench/render/gpu.sh [BUILD_DIR] [extra benchmark flags...]
set -euo pipefail
root=$(cd "$(dirname "$0")/../../.." && pwd)
build=${1:-$root/build-gpu}
shift || true

if ! command -v nvidia-smi >/dev/null 2>&1 || ! nvidia-smi -L >/dev/null 2>&1; then
  echo "gpu.sh: no NVIDIA GPU here (nvidia-smi finds none): skipped"
  exit 0
fi
icd=$(ls /usr/share/vulkan/icd.d/nvidia_icd*.json /etc/vulkan/icd.d/nvidia_icd*.json 2>/dev/null | head -1 || true)
if [[ -z "$icd" ]]; then
  echo "gpu.sh: an NVIDIA GPU but no NVIDIA Vulkan driver (nvidia_icd.json): skipped"
  exit 0
fi
nvidia-smi -L

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCOIF_BUILD_TESTS=ON -DCOIF_BUILD_BENCH=ON >/dev/null
cmake --build "$build" --target coif_bench_render -j"$(nproc)"

# The NVIDIA device, not lavapipe: only its ICD is loaded.
export VK_ICD_FILENAMES=$icd
export VK_DRIVER_FILES=$icd
"$build/tests/bench/render/coif_bench_render" \
  --benchmark_filter='RenderFrame/(30000|100000)/(720|1080)/' "$@"
