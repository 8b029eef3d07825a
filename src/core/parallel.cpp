#include "coif/core/parallel.h"

#include <unistd.h>

#include <cstdlib>

namespace coif {

int thread_count() { return omp_get_max_threads(); }

void ensure_passive_omp_wait_policy(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr) return;
  ::setenv("OMP_WAIT_POLICY", "passive", 1);
  // /proc/self/exe names this very binary even when argv[0] was found through PATH.
  ::execv("/proc/self/exe", argv);
  // execv returned: keep running with the default policy rather than fail.
}

}  // namespace coif
