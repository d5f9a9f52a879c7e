#include "mdock/vision/colour_rule.hpp"

#include <cmath>

namespace mdock::vision {

namespace {
int Q5(double ratio) { return static_cast<int>(std::lround(ratio * 32.0)); }
}  // namespace

ColourRule ColourRule::FromRatio(double dominance_ratio, int min_intensity) {
  return FromRatios(dominance_ratio, dominance_ratio, dominance_ratio, dominance_ratio,
                    min_intensity, min_intensity, dominance_ratio, min_intensity);
}

ColourRule ColourRule::FromRatios(double red_over_green, double red_over_blue,
                                  double green_over_red, double green_over_blue, int red_min,
                                  int green_min, double blue_ratio, int blue_min) {
  ColourRule rule;
  rule.red_over_green_q5 = Q5(red_over_green);
  rule.red_over_blue_q5 = Q5(red_over_blue);
  rule.green_over_red_q5 = Q5(green_over_red);
  rule.green_over_blue_q5 = Q5(green_over_blue);
  rule.blue_q5 = Q5(blue_ratio);
  rule.red_min = red_min;
  rule.green_min = green_min;
  rule.blue_min = blue_min;
  return rule;
}

}  // namespace mdock::vision
