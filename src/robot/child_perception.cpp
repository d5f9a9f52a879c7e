#include "mdock/robot/child_perception.hpp"

#include <string>
#include <vector>

#include "mdock/util/fail.hpp"
#include "mdock/util/range_check.hpp"

namespace mdock::robot {

ChildPerception::ChildPerception(const vision::DetectorParams& detector,
                                 const geometry::CameraIntrinsics& camera, double tilt_rad,
                                 bool own_detector)
    : camera_(camera), tilt_rad_(tilt_rad) {
  if (own_detector) {
#if MDOCK_FULL_FRAME_DETECTOR
    detector_.emplace(detector, vision::DetectorImpl::kFast);
    detector_->Reserve(camera.width_px, camera.height_px);
#else
    util::FailInvalidArgument(
        "child perception: this build has no whole-frame detector (give it detections)");
#endif
  } else {
    const std::vector<std::string> problems = detector.Validate();
    if (!problems.empty()) {
      util::FailInvalidArgument("invalid detector parameters: " + util::JoinProblems(problems));
    }
  }
}

Measurement ChildPerception::Features(const vision::Detection& detection) const {
  return {detection, control::FeaturesFromDetection(detection, camera_, tilt_rad_)};
}

// A build without the whole-frame detector (a board's firmware: it streams) links none of
// it: frames are then never looked at, only detections (Detected).
Measurement ChildPerception::Measure(const vision::ImageView& frame) {
#if MDOCK_FULL_FRAME_DETECTOR
  if (detector_) return Features(detector_->Detect(frame));
#endif
  static_cast<void>(frame);
  return Features(vision::Detection{vision::DetectStatus::kInvalidImage});
}

Measurement ChildPerception::Track(const vision::ImageView& frame) {
#if MDOCK_FULL_FRAME_DETECTOR
  if (detector_) {
    return Detected(tracking_ ? detector_->DetectTracked(frame, previous_)
                              : detector_->Detect(frame));
  }
#endif
  static_cast<void>(frame);
  return Detected(vision::Detection{vision::DetectStatus::kInvalidImage});
}

Measurement ChildPerception::Detected(const vision::Detection& detection) {
  previous_ = detection;
  tracking_ = detection.found();
  return Features(detection);
}

}  // namespace mdock::robot
