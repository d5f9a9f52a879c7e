#include "mdock/control/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "mdock/util/fail.hpp"
#include "mdock/util/range_check.hpp"

namespace mdock::control {
namespace {
constexpr double kHalfPi = 1.57079632679489661923;
}  // namespace

std::vector<std::string> Calibration::Validate() const {
  std::vector<std::string> e;
  using util::Bound;
  using util::CheckRange;
  CheckRange(e, "matching_distance_m", matching_distance_m, 0.0, 100.0, Bound::kOpen);
  CheckRange(e, "criterion_distance_m", criterion_distance_m, 0.0, 100.0, Bound::kOpen);
  CheckRange(e, "seu_px", seu_px, 0.0, 1e6, Bound::kOpen);
  if (flist.empty()) e.push_back("flist: must hold at least one (kh, su_px) entry, got none");
  for (std::size_t i = 0; i < flist.size(); ++i) {
    const std::string at = "flist[" + std::to_string(i) + "].";
    CheckRange(e, at + "kh", flist[i].kh, -1e3, 1e3);
    CheckRange(e, at + "su_px", flist[i].su_px, 0.0, 1e6, Bound::kOpen);
  }
  if (matching_distance_m > 0.0 && std::isfinite(matching_distance_m) &&
      std::isfinite(criterion_distance_m) && criterion_distance_m > matching_distance_m) {
    e.push_back("criterion_distance_m: must not exceed matching_distance_m (" +
                std::to_string(matching_distance_m) + "), got " +
                std::to_string(criterion_distance_m));
  }
  if (!lookup.abs_kh_ascending.empty() && (lookup.abs_kh_ascending.size() != flist.size() ||
                                           lookup.su_prefix_min_px.size() != flist.size())) {
    e.push_back("lookup: built for " + std::to_string(lookup.abs_kh_ascending.size()) +
                " entries but flist has " + std::to_string(flist.size()) +
                "; call PrepareLookup after changing flist");
  }
  return e;
}

void PrepareLookup(Calibration& calibration) {
  const std::vector<CalibrationEntry>& f = calibration.flist;
  std::vector<std::size_t> order(f.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::fabs(f[a].kh) < std::fabs(f[b].kh);
  });
  CriterionLookup& l = calibration.lookup;
  l.abs_kh_ascending.resize(f.size());
  l.su_prefix_min_px.resize(f.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    l.abs_kh_ascending[i] = std::fabs(f[order[i]].kh);
    const double su = f[order[i]].su_px;
    l.su_prefix_min_px[i] = i == 0 ? su : std::min(su, l.su_prefix_min_px[i - 1]);
  }
}

bool WithinCriterionDistance(const Calibration& calibration, double kh, double su_px) {
  if (!std::isfinite(kh) || !std::isfinite(su_px)) return false;
  const double abs_kh = std::fabs(kh);
  const CriterionLookup& l = calibration.lookup;
  const std::size_t n = calibration.flist.size();
  if (l.abs_kh_ascending.size() == n && l.su_prefix_min_px.size() == n) {
    // Entries with |kh_i| <= |kh| are a prefix; the smallest su_i among them decides.
    const auto end = std::upper_bound(l.abs_kh_ascending.begin(), l.abs_kh_ascending.end(), abs_kh);
    if (end == l.abs_kh_ascending.begin()) return false;
    return su_px >=
           l.su_prefix_min_px[static_cast<std::size_t>(end - l.abs_kh_ascending.begin()) - 1];
  }
  for (const CalibrationEntry& c : calibration.flist) {
    if (abs_kh >= std::fabs(c.kh) && su_px >= c.su_px) return true;
  }
  return false;
}

Calibration ModelCalibration(const geometry::CameraIntrinsics& camera,
                             const geometry::CameraMount& mount, double hgs_length_m,
                             double matching_distance_m, double criterion_distance_m,
                             double max_offset_rad, double offset_step_rad) {
  if (!(hgs_length_m > 0.0) || !(matching_distance_m > 0.0) || !(criterion_distance_m > 0.0) ||
      !(offset_step_rad > 0.0) || !(max_offset_rad >= 0.0) || !(max_offset_rad < 1.5)) {
    util::FailInvalidArgument(
        "ModelCalibration: hgs_length_m, matching_distance_m, criterion_distance_m and "
        "offset_step_rad must be positive, max_offset_rad in [0, 1.5)");
  }
  Calibration c;
  c.matching_distance_m = matching_distance_m;
  c.criterion_distance_m = criterion_distance_m;
  c.seu_px =
      geometry::PredictFeatures(camera, mount, {0.0, criterion_distance_m, kHalfPi}, hgs_length_m)
          .su_px;
  const int steps = static_cast<int>(std::floor(max_offset_rad / offset_step_rad + 1e-9));
  for (int i = -steps; i <= steps; ++i) {
    const geometry::BenchmarkPose pose{0.0, matching_distance_m, kHalfPi + i * offset_step_rad};
    const geometry::PredictedFeatures f =
        geometry::PredictFeatures(camera, mount, pose, hgs_length_m);
    // Head-on, eq. 6 gives kh = 0 exactly; cos(pi/2) in floating point would give ~1e-17,
    // which no measured |kh| = 0 could reach.
    if (f.in_front) c.flist.push_back(CalibrationEntry{i == 0 ? 0.0 : f.kh, f.su_px});
  }
  PrepareLookup(c);
  return c;
}

}  // namespace mdock::control
