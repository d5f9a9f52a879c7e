// What the child sees: the detector of section 3.1 on a camera frame, and the features it
// steers by (kh corrected for the camera's roll, control::FeaturesFromDetection). The
// child robot tracks the benchmark from frame to frame with it; a calibration measures
// single frames.
#pragma once

#include <optional>

#include "mdock/control/features.hpp"
#include "mdock/geometry/camera.hpp"
#include "mdock/vision/detection.hpp"
#include "mdock/vision/detector.hpp"
#include "mdock/vision/detector_params.hpp"
#include "mdock/vision/image_view.hpp"

namespace mdock::robot {

struct Measurement {
  vision::Detection detection;  // with its quality: NG, border points, fit, time
  control::Features features;
};

class ChildPerception {
 public:
  // Throws std::invalid_argument for bad detector parameters. Reserves the detector's
  // memory for frames of the camera's size: nothing is allocated per frame. Without
  // own_detector it only turns detections made elsewhere into features (Detected).
  ChildPerception(const vision::DetectorParams& detector, const geometry::CameraIntrinsics& camera,
                  double tilt_rad, bool own_detector = true);

  // The whole frame, independent of earlier frames.
  Measurement Measure(const vision::ImageView& frame);
  // Around the last frame's benchmark when it was found (falling back to the whole frame).
  Measurement Track(const vision::ImageView& frame);
  // A detection made outside (a streaming detector), as Track would have given it.
  Measurement Detected(const vision::Detection& detection);
  // Forget the last frame (a new docking).
  void Reset() { tracking_ = false; }

  // Only with own_detector.
  const vision::Detector& detector() const { return *detector_; }
  const geometry::CameraIntrinsics& camera() const { return camera_; }

 private:
  Measurement Features(const vision::Detection& detection) const;

  std::optional<vision::Detector> detector_;
  geometry::CameraIntrinsics camera_;
  double tilt_rad_;
  vision::Detection previous_;
  bool tracking_ = false;
};

}  // namespace mdock::robot
