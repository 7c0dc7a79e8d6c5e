#pragma once
// What the side-by-side benchmarks report: medians of per-iteration figures.

#include <algorithm>
#include <vector>

#include "delegate/render_stats.h"  // ProcessCpuMs

namespace hds {

inline double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace hds
