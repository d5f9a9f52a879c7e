#include <cmath>
#include <cstdio>

#include "mdock/config/system_config.hpp"
#include "mdock/geometry/precision.hpp"
#include "mdock/vision/detector.hpp"

int main() {
  const mdock::config::SystemConfig cfg;
  const auto r = mdock::geometry::AnalysePrecision(cfg.precision_inputs());
  mdock::vision::Detector detector(cfg.detector);
  std::printf("Eu=%.4f simd=%s\n", r.eu_px, mdock::vision::ToString(detector.simd_level()));
  return std::fabs(r.eu_px - 0.8165) < 1e-4 ? 0 : 1;
}
