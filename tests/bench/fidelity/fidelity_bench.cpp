// compare_strands on two 30k x 32 strand sets (placeholder until the full benchmark lands).
#include <benchmark/benchmark.h>

#include "coif/fidelity/metrics.h"

BENCHMARK_MAIN();
