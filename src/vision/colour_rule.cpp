#include "mdock/vision/colour_rule.hpp"

#include <cmath>

namespace mdock::vision {

ColourRule ColourRule::FromRatio(double dominance_ratio, int min_intensity) {
  ColourRule rule;
  rule.ratio_q5 = static_cast<int>(std::lround(dominance_ratio * 32.0));
  rule.min_intensity = min_intensity;
  return rule;
}

}  // namespace mdock::vision
