#include "mdock/sim/team_video.hpp"

#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "mdock/sim/proximity.hpp"
#include "mdock/sim/run_video.hpp"

namespace mdock::sim {

namespace {

constexpr int kTileWidthPx = 320;
constexpr int kTileHeightPx = 240;

}  // namespace

TeamVideo::TeamVideo(const WorldConfig& config, int children)
    : config_(config),
      parts_(BuildMotherParts(config.world)),
      collision_(config.world, parts_),
      children_(children) {
  const geometry::CameraIntrinsics intrinsics = config.system.intrinsics();
  style_.camera_half_fov_rad = std::atan((intrinsics.width_px - 1) / 2.0 / intrinsics.kx_px);
  style_.width_px = style_.height_px = std::max(480, kTileHeightPx * children);
  // The whole neighbourhood of the mother at one scale, not the fit to one child.
  style_.metres_per_pixel = 5.0 / style_.width_px;
  style_.view_centre_W = Point2{0.0, 0.0};
  trails_.resize(static_cast<std::size_t>(children));
}

bool TeamVideo::Open(const std::string& path) {
  const cv::Size cameras_px(kTileWidthPx, kTileHeightPx * children_);
  const cv::Size frame_px = SideBySideFrameSize(cameras_px, {style_.width_px, style_.height_px});
  return video_.Open(path, config_.simulation.camera_rate_hz, frame_px);
}

void TeamVideo::Observe(const TeamFrameView& f) {
  const std::size_t n = f.X_WK.size();
  for (std::size_t i = 0; i < n && i < trails_.size(); ++i) {
    if (f.on_floor[i]) trails_[i].push_back({f.X_WK[i].x_m, f.X_WK[i].y_m});
  }
  char caption[96];
  std::snprintf(caption, sizeof caption, "t %.1f s | frame %u", f.t_s, f.frame);
  style_.caption = caption;
  // The first child on the floor is drawn by DrawTopDown (with its camera wedge), the
  // others over it.
  std::size_t first = 0;
  while (first < n && !f.on_floor[first]) ++first;
  const Pose2 hidden{1e3, 1e3, 0.0};
  // The others on the floor block the first one's view.
  std::vector<Box> others_W;
  for (std::size_t i = 0; i < n; ++i) {
    if (i == first || !f.on_floor[i]) continue;
    Box b = ChildFootprintBox(config_.world.child);
    b.X_PB = f.X_WK[i];
    others_W.push_back(b);
  }
  DrawTopDown(config_.world, parts_, f.X_WM, first < n ? f.X_WK[first] : hidden,
              first < n ? trails_[first] : std::vector<Point2>{}, style_, topdown_, others_W);
  const TopDownMapping map = ComputeTopDownMapping(config_.world, parts_, f.X_WM,
                                                   first < n ? f.X_WK[first] : hidden, {}, style_);
  const Rgb& c = config_.world.child.colour;
  for (std::size_t i = 0; i < n; ++i) {
    if (!f.on_floor[i]) continue;
    std::vector<cv::Point> poly;
    for (const Point2& p : collision_.ChildFootprint(f.X_WK[i])) {
      const cv::Point2d q = map.ToPixel(p);
      poly.emplace_back(static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y)));
    }
    if (i != first) cv::fillConvexPoly(topdown_, poly, cv::Scalar(c.b, c.g, c.r), cv::LINE_AA);
    for (std::size_t k = 1; k < trails_[i].size() && i != first; ++k) {
      cv::line(topdown_, map.ToPixel(trails_[i][k - 1]), map.ToPixel(trails_[i][k]),
               style_.trail_bgr, 1, cv::LINE_AA);
    }
    const cv::Point2d centre = map.ToPixel({f.X_WK[i].x_m, f.X_WK[i].y_m});
    cv::putText(topdown_, std::to_string(i + 1), centre + cv::Point2d(8, -8),
                cv::FONT_HERSHEY_SIMPLEX, 0.5, style_.text_bgr, 1, cv::LINE_AA);
  }
  // The cameras, stacked; a child in a capsule shows black.
  cameras_.create(kTileHeightPx * children_, kTileWidthPx, CV_8UC3);
  cameras_.setTo(cv::Scalar(0, 0, 0));
  for (std::size_t i = 0; i < n && static_cast<int>(i) < children_; ++i) {
    cv::Mat tile =
        cameras_(cv::Rect(0, static_cast<int>(i) * kTileHeightPx, kTileWidthPx, kTileHeightPx));
    if (f.on_floor[i] && !f.cameras_bgr[i].empty()) {
      cv::resize(f.cameras_bgr[i], tile, tile.size(), 0, 0, cv::INTER_AREA);
      // Its detection, below the tile's label.
      if (f.detections != nullptr && i < f.detections->size()) {
        DrawCameraOverlay((*f.detections)[i], tile,
                          static_cast<double>(tile.cols) / f.cameras_bgr[i].cols, 20);
      }
    }
    cv::putText(tile, "child " + std::to_string(i + 1) + (f.on_floor[i] ? "" : " (stowed)"),
                {6, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  video_.Write(cameras_, topdown_);
}

}  // namespace mdock::sim
