#include "mdock/sim/run_video.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

namespace mdock::sim {

namespace {

// Text that reads on any background: white over a black outline.
void OutlinedText(cv::Mat& bgr, const std::string& text, cv::Point origin_px, double scale) {
  cv::putText(bgr, text, origin_px, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 3,
              cv::LINE_AA);
  cv::putText(bgr, text, origin_px, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(255, 255, 255), 1,
              cv::LINE_AA);
}

void Dots(cv::Mat& bgr, const std::vector<vision::PointPx>* points, double k,
          const cv::Scalar& colour) {
  if (points == nullptr) return;
  for (const vision::PointPx& p : *points) {
    cv::circle(bgr, cv::Point2d(p.u * k, p.v * k), 1, colour, cv::FILLED, cv::LINE_8);
  }
}

}  // namespace

void DrawCameraOverlay(const CameraDetection& seen, cv::Mat& bgr, double image_to_px, int top_px) {
  const double k = image_to_px;
  // Text scaled to the image: 0.5 at the paper's 640 px.
  const double scale = std::clamp(bgr.cols / 1280.0, 0.35, 1.0);
  const int line_px = static_cast<int>(std::lround(40.0 * scale));
  const cv::Point first_line(8, top_px + line_px);
  const vision::Detection* d = seen.detection;
  char text[160];
  if (d == nullptr) {
    OutlinedText(bgr, "no detection", first_line, scale);
    return;
  }
  if (!d->found()) {
    std::snprintf(text, sizeof text, "not found (%s)", vision::ToString(d->status));
    OutlinedText(bgr, text, first_line, scale);
    return;
  }
  // H_GS as fitted: slope kh through the lateral border points' mean, over their extent
  // (su columns); through Ih over su when the points are not at hand.
  double min_u = d->uh_px - d->su_px / 2.0, max_u = d->uh_px + d->su_px / 2.0;
  double mean_u = d->uh_px, mean_v = d->vh_px;
  const std::vector<vision::PointPx>* border = seen.border_points;
  if (border != nullptr && !border->empty()) {
    min_u = max_u = border->front().u;
    mean_u = mean_v = 0.0;
    for (const vision::PointPx& p : *border) {
      min_u = std::min<double>(min_u, p.u);
      max_u = std::max<double>(max_u, p.u);
      mean_u += p.u;
      mean_v += p.v;
    }
    mean_u /= static_cast<double>(border->size());
    mean_v /= static_cast<double>(border->size());
  }
  cv::line(bgr, cv::Point2d(min_u, mean_v + d->kh * (min_u - mean_u)) * k,
           cv::Point2d(max_u, mean_v + d->kh * (max_u - mean_u)) * k, cv::Scalar(255, 0, 255), 1,
           cv::LINE_AA);
  const cv::Point2d ih_px(d->uh_px * k, d->vh_px * k);
  const int ring_px = std::max(4, static_cast<int>(std::lround(8.0 * scale * 2.0)));
  cv::circle(bgr, ih_px, ring_px + 1, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::circle(bgr, ih_px, ring_px, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  // The points over the line and the ring, so that each shows.
  Dots(bgr, seen.vertical_border_points, k, cv::Scalar(0, 255, 255));
  Dots(bgr, border, k, cv::Scalar(255, 255, 0));
  std::snprintf(text, sizeof text, "Ih (%.1f, %.1f) px  su %.1f px  NG %d", d->uh_px, d->vh_px,
                d->su_px, d->ng);
  OutlinedText(bgr, text, first_line, scale);
  std::snprintf(text, sizeof text, "kh %+.4f raw, %+.4f roll-corrected", d->kh, seen.kh_corrected);
  OutlinedText(bgr, text, {first_line.x, first_line.y + line_px}, scale);
}

RunVideo::RunVideo(const WorldConfig& config)
    : config_(config), parts_(BuildMotherParts(config.world)) {
  const geometry::CameraIntrinsics intrinsics = config.system.intrinsics();
  style_.camera_half_fov_rad = std::atan((intrinsics.width_px - 1) / 2.0 / intrinsics.kx_px);
}

bool RunVideo::Open(const std::string& path) {
  const geometry::CameraIntrinsics intrinsics = config_.system.intrinsics();
  const cv::Size camera_px(intrinsics.width_px, intrinsics.height_px);
  const cv::Size frame_px = SideBySideFrameSize(camera_px, {style_.width_px, style_.height_px});
  return video_.Open(path, config_.simulation.camera_rate_hz, frame_px);
}

void RunVideo::Observe(const FrameView& f) {
  trail_.push_back({f.X_WK.x_m, f.X_WK.y_m});
  char caption[160];
  std::snprintf(caption, sizeof caption, "t %.1f s | child %s | mother %s | %s", f.t_s,
                control::ToString(f.child), control::ToString(f.mother),
                f.found ? "seen" : "not seen");
  style_.caption = caption;
  DrawTopDown(config_.world, parts_, f.X_WM, f.X_WK, trail_, style_, topdown_);
  f.camera_bgr.copyTo(camera_);
  DrawCameraOverlay(f.seen, camera_);
  video_.Write(camera_, topdown_);
}

}  // namespace mdock::sim
