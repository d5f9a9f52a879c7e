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

}  // namespace mdock::app
