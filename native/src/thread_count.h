// How many OpenMP threads a parallel loop of the library starts (FitOptions::threads, HeatOptions::threads).
#pragma once

#include <omp.h>

#include <algorithm>

namespace graphcvt {

// 0 asks for all cores (OpenMP's default). A request for more threads than the machine has processors starts only
// as many: more would only share them, and each thread holds its own scratch (the heat's per-thread weights are a
// row per vertex), so that 100,000 asked for crashed the process.
inline int thread_count(int requested) {
  return requested > 0 ? std::min(requested, omp_get_num_procs()) : omp_get_max_threads();
}

}  // namespace graphcvt
