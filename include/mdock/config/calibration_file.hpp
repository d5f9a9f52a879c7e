// The calibration file: Remark 2's flist and eq. 7's seu as pre-measured on the robot (from
// real images) or in the simulator (`mdock calibrate`). Both write this same format:
//
//   calibration:
//     source: simulation            # free text: how it was measured
//     matching_distance_m: 0.45     # where flist was recorded (C2)
//     criterion_distance_m: 0.22    # de, where seu was measured head-on (eq. 7)
//     seu_px: 334.1
//     flist:                        # (kh, su) at matching_distance_m around the benchmark
//       - {angle_deg: -60, kh: 0.081, su_px: 83.2}   # angle_deg optional, for the record
//       - ...
#pragma once

#include <string>
#include <vector>

#include "mdock/control/calibration.hpp"

namespace mdock::config {

struct CalibrationFile {
  std::string source;
  control::Calibration calibration;  // with its lookup prepared
  std::vector<double> angles_deg;    // per flist entry; NaN where not given
};

// Throws ConfigError (one line naming the file and every bad field).
CalibrationFile LoadCalibrationFile(const std::string& path);
CalibrationFile ParseCalibrationFile(const std::string& yaml_text, const std::string& source_name);

// The YAML text of a calibration file (a header comment, then the mapping above).
std::string FormatCalibrationFile(const CalibrationFile& file, const std::string& header_comment);

}  // namespace mdock::config
