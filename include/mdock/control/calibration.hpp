// The pre-measured features the task machines compare against: Remark 2's flist (condition
// C2) and eq. 7's su criterion seu at the criterion distance de (condition C3).
#pragma once

#include <string>
#include <vector>

#include "mdock/geometry/benchmark_projection.hpp"
#include "mdock/geometry/camera.hpp"

namespace mdock::control {

// One recorded (kh, su) pair of Remark 2.
struct CalibrationEntry {
  double kh = 0.0;
  double su_px = 0.0;
};

// Remark 2's flist in the form C2 needs: |kh_i| ascending, and the prefix minima of su_i,
// so that C2 is one binary search. Built from flist by PrepareLookup.
struct CriterionLookup {
  std::vector<double> abs_kh_ascending;  // |kh_i|, sorted ascending
  std::vector<double> su_prefix_min_px;  // min of su_j over the first i + 1 sorted entries
};

struct Calibration {
  // Remark 2: flist was recorded with the child put at this distance around the benchmark,
  // its camera pointing at the entrance; within it the child switches to matching (C2).
  double matching_distance_m = 0.5;
  std::vector<CalibrationEntry> flist;
  // Eq. 7: de, the visual perception criterion distance, and seu, su measured there
  // head-on along the entry direction.
  double criterion_distance_m = 0.22;
  double seu_px = 203.0;
  // Built from flist by PrepareLookup; when it does not match flist's size,
  // WithinCriterionDistance scans flist instead (same answer, O(n)).
  CriterionLookup lookup;

  // One line per problem, naming the field ("flist[3].su_px: ..."); empty when usable.
  std::vector<std::string> Validate() const;
};

// Sorts flist by |kh| into calibration.lookup (call once, after filling flist).
void PrepareLookup(Calibration& calibration);

// Remark 2 (condition C2): within the criterion distance iff some recorded entry i has
// |kh| >= |kh_i| and su >= su_i. O(log n) with the lookup, no allocation.
bool WithinCriterionDistance(const Calibration& calibration, double kh, double su_px);

// A calibration recorded from the model instead of the robot (eqs. 1-6): the child at
// matching_distance_m from Ih, pointing at it (xe = 0), the entry turned by the offsets
// 0, +-step, ..., +-max_offset from head-on; seu from the pose (0, de, pi/2). The lookup
// is prepared. Throws std::invalid_argument on a non-positive distance, length or step.
Calibration ModelCalibration(const geometry::CameraIntrinsics& camera,
                             const geometry::CameraMount& mount, double hgs_length_m,
                             double matching_distance_m, double criterion_distance_m,
                             double max_offset_rad = 0.5236, double offset_step_rad = 0.0436);

}  // namespace mdock::control
