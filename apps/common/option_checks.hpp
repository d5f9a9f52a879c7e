// Option checks with short messages (CLI11's ranges print 300-digit limits and let NaN by).
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>
#include <sstream>
#include <string>

namespace mdock::app {

inline CLI::Validator FiniteInRange(double lo, double hi) {
  std::ostringstream range;
  range << "[" << lo << ", " << hi << "]";
  const std::string text = range.str();
  return CLI::Validator(
      [lo, hi, text](std::string& value) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(value.c_str(), &end);
        if (value.empty() || end != value.c_str() + value.size() || !std::isfinite(v) || v < lo ||
            v > hi) {
          return "must be a number in " + text + ", got '" + value + "'";
        }
        return std::string();
      },
      "in " + text);
}

// A seed: a decimal integer in [0, 2^64 - 1]. (CLI11 alone turns "-1" and an overlong
// number into 2^64 - 1 without a word.)
inline CLI::Validator SeedCheck() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        const std::string limit = "18446744073709551615";
        const bool digits = !value.empty() && value.size() <= limit.size() &&
                            value.find_first_not_of("0123456789") == std::string::npos;
        if (!digits || (value.size() == limit.size() && value > limit)) {
          return "must be an integer in [0, " + limit + "], got '" + value + "'";
        }
        return std::string();
      },
      "in [0, 2^64 - 1]");
}

}  // namespace mdock::app
