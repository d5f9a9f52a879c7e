// The last N values of a long-running stream (a robot's detection times), in fixed memory:
// a robot that runs for days keeps the same few kilobytes, and nothing is allocated.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>

#include "mdock/util/quantile.hpp"

namespace mdock::util {

template <std::size_t N>
class BoundedWindow {
 public:
  void Add(double value) {
    values_[next_] = value;
    next_ = (next_ + 1) % N;
    if (size_ < N) ++size_;
  }
  std::size_t size() const { return size_; }
  // The nearest-rank quantile (util::Quantile) of the values in the window; 0 when empty.
  double Quantile(double q) const {
    std::array<double, N> scratch;
    std::copy(values_.begin(), values_.begin() + static_cast<std::ptrdiff_t>(size_),
              scratch.begin());
    return QuantileInPlace(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(size_),
                           q);
  }

 private:
  std::array<double, N> values_{};
  std::size_t next_ = 0;
  std::size_t size_ = 0;
};

}  // namespace mdock::util
