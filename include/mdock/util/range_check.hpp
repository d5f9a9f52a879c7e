// The one range check every validator uses, so that all of them word a problem alike.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace mdock::util {

enum class Bound { kClosed, kOpen };

// Appends "<field>: must be in [lo, hi], got <value>" (with ( or ) for open bounds)
// unless value is finite and within the bounds.
inline void CheckRange(std::vector<std::string>& problems, const std::string& field, double value,
                       double lo, double hi, Bound low = Bound::kClosed,
                       Bound high = Bound::kClosed) {
  const bool low_ok = low == Bound::kOpen ? value > lo : value >= lo;
  const bool high_ok = high == Bound::kOpen ? value < hi : value <= hi;
  if (std::isfinite(value) && low_ok && high_ok) return;
  // %g is what an ostream writes for a double by default; snprintf needs no iostreams (a
  // firmware image without them is a tenth of the size).
  const auto g = [](double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return std::string(buf);
  };
  problems.push_back(field + ": must be in " + (low == Bound::kOpen ? "(" : "[") + g(lo) + ", " +
                     g(hi) + (high == Bound::kOpen ? ")" : "]") + ", got " + g(value));
}

// The problems on one line, "; "-separated, for a message that names them all.
inline std::string JoinProblems(const std::vector<std::string>& problems) {
  std::string line;
  for (const std::string& p : problems) line += (line.empty() ? "" : "; ") + p;
  return line;
}

}  // namespace mdock::util
