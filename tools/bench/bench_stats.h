#pragma once
// What the side-by-side benchmarks report: medians of per-iteration figures.

#include <time.h>

#include <algorithm>
#include <vector>

namespace hds {

inline double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// CPU time of the whole process (every llvmpipe worker thread included), ms. On a machine that
// other jobs share, wall time measures the load as much as the work; CPU time mostly the work.
inline double ProcessCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

}  // namespace hds
