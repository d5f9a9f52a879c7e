// Numbers in files at a fixed number of decimals, so that the same data give the same bytes.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace mdock::util {

// "%.<decimals>f", and "nan" for anything not finite.
inline std::string FixedDecimals(double value, int decimals) {
  if (!std::isfinite(value)) return "nan";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

}  // namespace mdock::util
