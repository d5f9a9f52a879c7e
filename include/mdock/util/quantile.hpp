// The q-quantile of a sample by nearest rank (the ceil(q n)-th smallest value; q = 0 the
// smallest), for the latencies and times the tools report.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <vector>

namespace mdock::util {

// Reorders [first, last); 0 for an empty range.
template <class RandomIt>
double QuantileInPlace(RandomIt first, RandomIt last, double q) {
  const auto n = static_cast<std::size_t>(std::distance(first, last));
  if (n == 0) return 0.0;
  const double rank = std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(n));
  const std::size_t k = std::min(n - 1, rank > 0 ? static_cast<std::size_t>(rank) - 1 : 0);
  std::nth_element(first, first + static_cast<std::ptrdiff_t>(k), last);
  return first[static_cast<std::ptrdiff_t>(k)];
}

// 0 for an empty sample. Takes a copy: the caller's order is kept.
inline double Quantile(std::vector<double> v, double q) {
  return QuantileInPlace(v.begin(), v.end(), q);
}

}  // namespace mdock::util
