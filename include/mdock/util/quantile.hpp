// The q-quantile of a sample by nearest rank (the ceil(q n)-th smallest value; q = 0 the
// smallest), for the latencies and times the tools report.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace mdock::util {

// 0 for an empty sample. Takes a copy: the caller's order is kept.
inline double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const double rank = std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size()));
  const std::size_t k = std::min(v.size() - 1, rank > 0 ? static_cast<std::size_t>(rank) - 1 : 0);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace mdock::util
