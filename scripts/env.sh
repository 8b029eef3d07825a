# Sourced by the scripts: the environment Coif runs in here (Mesa lavapipe as the Vulkan driver,
# a private XDG_RUNTIME_DIR, OpenMP's passive wait policy for small shared-core machines).
export VK_ICD_FILENAMES=${VK_ICD_FILENAMES:-/usr/share/vulkan/icd.d/lvp_icd.x86_64.json}
if [[ -z "${XDG_RUNTIME_DIR:-}" || ! -w "${XDG_RUNTIME_DIR}" ]]; then
  export XDG_RUNTIME_DIR=$(mktemp -d /tmp/coif-runtime.XXXXXX)
fi
chmod 700 "$XDG_RUNTIME_DIR"
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
COIF_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export COIF_ROOT
COIF_JOBS=${COIF_JOBS:-$(nproc)}
