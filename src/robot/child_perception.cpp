#include "mdock/robot/child_perception.hpp"

namespace mdock::robot {

ChildPerception::ChildPerception(const vision::DetectorParams& detector,
                                 const geometry::CameraIntrinsics& camera, double tilt_rad)
    : detector_(detector, vision::DetectorImpl::kFast), camera_(camera), tilt_rad_(tilt_rad) {
  detector_.Reserve(camera.width_px, camera.height_px);
}

Measurement ChildPerception::Features(const vision::Detection& detection) const {
  return {detection, control::FeaturesFromDetection(detection, camera_, tilt_rad_)};
}

Measurement ChildPerception::Measure(const vision::ImageView& frame) {
  return Features(detector_.Detect(frame));
}

Measurement ChildPerception::Track(const vision::ImageView& frame) {
  const vision::Detection d =
      tracking_ ? detector_.DetectTracked(frame, previous_) : detector_.Detect(frame);
  previous_ = d;
  tracking_ = d.found();
  return Features(d);
}

}  // namespace mdock::robot
