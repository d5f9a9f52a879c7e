#include "mdock/sim/topdown_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "mdock/sim/proximity.hpp"

namespace mdock::sim {
namespace {

// Sub-pixel precision of OpenCV's drawing (coordinates in 1/16 px), so that slow motion
// moves smoothly instead of in whole-pixel steps.
constexpr int kShiftBits = 4;
constexpr double kShiftScale = 1 << kShiftBits;

cv::Scalar ToBgr(const Rgb& c) { return cv::Scalar(c.b, c.g, c.r); }

cv::Scalar Darker(const cv::Scalar& c) { return c * 0.55; }

cv::Point ToFixed(const cv::Point2d& p_px) {
  return {static_cast<int>(std::lround(p_px.x * kShiftScale)),
          static_cast<int>(std::lround(p_px.y * kShiftScale))};
}

std::vector<Point2> BoxCornersIn(const Pose2& X_WP, const Box& box_in_P) {
  std::vector<Point2> corners = FootprintCorners(box_in_P);
  for (Point2& p : corners) p = Transform(X_WP, p);
  return corners;
}

Box ChildBox(const ChildSpec& child, const Pose2& X_WK) {
  Box box;
  box.X_PB = X_WK;
  box.length_m = child.length_m;
  box.width_m = child.width_m;
  box.colour = child.colour;
  return box;
}

class Painter {
 public:
  Painter(cv::Mat& bgr, const TopDownMapping& map) : bgr_(bgr), map_(map) {}

  std::vector<cv::Point> Fixed(const std::vector<Point2>& points_W) const {
    std::vector<cv::Point> out;
    out.reserve(points_W.size());
    for (const Point2& p : points_W) out.push_back(ToFixed(map_.ToPixel(p)));
    return out;
  }

  void Polygon(const std::vector<Point2>& points_W, const cv::Scalar& fill,
               const cv::Scalar& outline) {
    const std::vector<std::vector<cv::Point>> polys{Fixed(points_W)};
    cv::fillPoly(bgr_, polys, fill, cv::LINE_AA, kShiftBits);
    cv::polylines(bgr_, polys, true, outline, 1, cv::LINE_AA, kShiftBits);
  }

  void Line(const Point2& a_W, const Point2& b_W, const cv::Scalar& colour, int thickness_px) {
    cv::line(bgr_, ToFixed(map_.ToPixel(a_W)), ToFixed(map_.ToPixel(b_W)), colour, thickness_px,
             cv::LINE_AA, kShiftBits);
  }

  void Polyline(const std::vector<Point2>& points_W, const cv::Scalar& colour, int thickness_px) {
    if (points_W.size() < 2) return;
    const std::vector<std::vector<cv::Point>> polys{Fixed(points_W)};
    cv::polylines(bgr_, polys, false, colour, thickness_px, cv::LINE_AA, kShiftBits);
  }

 private:
  cv::Mat& bgr_;
  const TopDownMapping& map_;
};

void DrawGrid(const TopDownMapping& map, const TopDownStyle& style, cv::Mat& bgr) {
  if (style.grid_spacing_m <= 0.0) return;
  const double half_w_m = map.width_px * map.metres_per_pixel / 2.0;
  const double half_h_m = map.height_px * map.metres_per_pixel / 2.0;
  Painter paint(bgr, map);
  const double s = style.grid_spacing_m;
  for (double x = std::floor((map.centre_W.x_m - half_w_m) / s) * s;
       x <= map.centre_W.x_m + half_w_m; x += s) {
    paint.Line({x, map.centre_W.y_m - half_h_m}, {x, map.centre_W.y_m + half_h_m}, style.grid_bgr,
               1);
  }
  for (double y = std::floor((map.centre_W.y_m - half_h_m) / s) * s;
       y <= map.centre_W.y_m + half_h_m; y += s) {
    paint.Line({map.centre_W.x_m - half_w_m, y}, {map.centre_W.x_m + half_w_m, y}, style.grid_bgr,
               1);
  }
}

// The field-of-view wedge (FieldOfViewOutline) as a translucent fill, blended so that the
// floor grid shows through; returns the wedge, whose outline is drawn over the mother.
std::vector<Point2> DrawFovWedge(const WorldSpec& world, const MotherParts& parts,
                                 const Pose2& X_WM, const Pose2& X_WK,
                                 const std::vector<Box>& others_W, const TopDownMapping& map,
                                 const TopDownStyle& style, cv::Mat& bgr) {
  if (style.camera_half_fov_rad <= 0.0 || style.fov_rays < 2) return {};
  std::vector<Point2> wedge =
      FieldOfViewOutline(world, parts, X_WM, X_WK, style.camera_half_fov_rad, style.fov_max_range_m,
                         style.fov_rays, others_W);
  cv::Mat filled = bgr.clone();
  Painter paint_filled(filled, map);
  paint_filled.Polygon(wedge, style.fov_bgr, style.fov_bgr);
  cv::addWeighted(filled, style.fov_alpha, bgr, 1.0 - style.fov_alpha, 0.0, bgr);
  return wedge;
}

// Height of the caption strip at the top; the text scales with the image width.
double TextScale(int width_px) { return std::clamp(width_px / 960.0, 0.35, 0.8); }
int CaptionStripPx(const TopDownStyle& style, int width_px) {
  return style.caption.empty() ? 0 : static_cast<int>(std::lround(40.0 * TextScale(width_px)));
}

void DrawText(const std::string& text, cv::Point origin_px, double scale, const cv::Scalar& colour,
              cv::Mat& bgr) {
  cv::putText(bgr, text, origin_px, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

}  // namespace

std::vector<Point2> FieldOfViewOutline(const WorldSpec& world, const MotherParts& parts,
                                       const Pose2& X_WM, const Pose2& X_WK, double half_fov_rad,
                                       double max_range_m, int rays,
                                       const std::vector<Box>& others_W) {
  const Pose2 X_WCam = Compose(X_WK, CameraGroundInChild(world.child));
  const Point2 origin_W{X_WCam.x_m, X_WCam.y_m};
  const double camera_z_m = world.child.camera_height_m;
  const auto blocks = [camera_z_m](const Box& b) {
    return b.z_min_m <= camera_z_m && camera_z_m <= b.z_max_m;
  };
  // Only what stands across the camera's height blocks it: not the low platform, over
  // which it sees the benchmark.
  std::vector<const Box*> mother;
  for (const Box* b : {&parts.body, &parts.left_wall, &parts.right_wall, &parts.platform}) {
    if (blocks(*b)) mother.push_back(b);
  }
  std::vector<Box> clutter = world.room.ClutterBoxes();
  clutter.insert(clutter.end(), others_W.begin(), others_W.end());
  clutter.erase(
      std::remove_if(clutter.begin(), clutter.end(), [&](const Box& b) { return !blocks(b); }),
      clutter.end());

  // Bearings about the heading: evenly across, and just either side of each corner of the
  // mother's parts in view, where the outline jumps from her to what lies behind.
  std::vector<double> bearings;
  const int n = std::max(rays, 2);
  for (int i = 0; i < n; ++i) bearings.push_back(-half_fov_rad + 2.0 * half_fov_rad * i / (n - 1));
  constexpr double kBesideRad = 1e-6;
  for (const Box* b : mother) {
    for (const Point2& corner_M : FootprintCorners(*b)) {
      const Point2 c = Transform(Inverse(X_WCam), Transform(X_WM, corner_M));
      const double bearing = std::atan2(c.y_m, c.x_m);
      for (const double a : {bearing - kBesideRad, bearing + kBesideRad}) {
        if (std::abs(a) < half_fov_rad) bearings.push_back(a);
      }
    }
  }
  std::sort(bearings.begin(), bearings.end());

  std::vector<Point2> outline{origin_W};
  outline.reserve(bearings.size() + 1);
  for (const double bearing : bearings) {
    const double direction_rad = X_WCam.yaw_rad + bearing;
    double range_m = RayToRoomWallM(origin_W, direction_rad, world.room.half_size_m);
    if (max_range_m > 0.0) range_m = std::min(range_m, max_range_m);
    for (const Box* b : mother) {
      range_m = std::min(range_m, RayToBoxM(origin_W, direction_rad, *b, X_WM));
    }
    for (const Box& b : clutter) {
      range_m = std::min(range_m, RayToBoxM(origin_W, direction_rad, b, Pose2{}));
    }
    outline.push_back(
        Transform(X_WCam, {range_m * std::cos(bearing), range_m * std::sin(bearing)}));
  }
  return outline;
}

cv::Point2d TopDownMapping::ToPixel(const Point2& p_W) const {
  // Pixel centres are at integer coordinates; the view centre goes to (w/2, h/2), a pixel
  // centre, so that grid lines through it are crisp. y of W points up, v down.
  return {width_px / 2.0 + (p_W.x_m - centre_W.x_m) / metres_per_pixel,
          height_px / 2.0 - (p_W.y_m - centre_W.y_m) / metres_per_pixel};
}

TopDownMapping ComputeTopDownMapping(const WorldSpec& world, const MotherParts& parts,
                                     const Pose2& X_WM, const Pose2& X_WK,
                                     const std::vector<Point2>& child_trail_W,
                                     const TopDownStyle& style) {
  TopDownMapping map;
  map.width_px = std::max(style.width_px, 1);
  map.height_px = std::max(style.height_px, 1);

  // What must stay in view: the mother's parts, the child's footprint and its trail.
  std::vector<Point2> keep;
  for (const Box* box : {&parts.body, &parts.left_wall, &parts.right_wall, &parts.platform}) {
    for (const Point2& p : BoxCornersIn(X_WM, *box)) keep.push_back(p);
  }
  for (const Point2& p : FootprintCorners(ChildBox(world.child, X_WK))) keep.push_back(p);
  keep.insert(keep.end(), child_trail_W.begin(), child_trail_W.end());

  double min_x = keep.front().x_m, max_x = min_x, min_y = keep.front().y_m, max_y = min_y;
  for (const Point2& p : keep) {
    min_x = std::min(min_x, p.x_m);
    max_x = std::max(max_x, p.x_m);
    min_y = std::min(min_y, p.y_m);
    max_y = std::max(max_y, p.y_m);
  }

  if (style.view_centre_W) {
    map.centre_W = *style.view_centre_W;
  } else if (style.metres_per_pixel > 0.0) {
    map.centre_W = {(X_WM.x_m + X_WK.x_m) / 2.0, (X_WM.y_m + X_WK.y_m) / 2.0};
  } else {
    map.centre_W = {(min_x + max_x) / 2.0, (min_y + max_y) / 2.0};
  }

  if (style.metres_per_pixel > 0.0) {
    map.metres_per_pixel = style.metres_per_pixel;
    return map;
  }
  // Fit below the caption strip. Half extents are taken about the chosen centre, so that a
  // given centre still keeps everything in view.
  const int strip_px = CaptionStripPx(style, map.width_px);
  const int usable_h_px = std::max(map.height_px - strip_px, 1);
  const double half_x_m =
      std::max(max_x - map.centre_W.x_m, map.centre_W.x_m - min_x) + style.margin_m;
  const double half_y_m =
      std::max(max_y - map.centre_W.y_m, map.centre_W.y_m - min_y) + style.margin_m;
  double mpp = std::max(2.0 * half_x_m / map.width_px, 2.0 * half_y_m / usable_h_px);
  mpp = std::max(mpp, style.min_view_extent_m / std::min(map.width_px, usable_h_px));
  map.metres_per_pixel = mpp;
  // Moving the view centre up by half the strip moves the fitted box down into the area
  // below it.
  if (!style.view_centre_W) map.centre_W.y_m += strip_px / 2.0 * mpp;
  return map;
}

void DrawTopDown(const WorldSpec& world, const MotherParts& parts, const Pose2& X_WM,
                 const Pose2& X_WK, const std::vector<Point2>& child_trail_W,
                 const TopDownStyle& style, cv::Mat& bgr, const std::vector<Box>& others_W) {
  const TopDownMapping map = ComputeTopDownMapping(world, parts, X_WM, X_WK, child_trail_W, style);
  bgr.create(map.height_px, map.width_px, CV_8UC3);
  bgr.setTo(style.background_bgr);
  Painter paint(bgr, map);

  DrawGrid(map, style, bgr);

  // The room: a square centred on the mother's (fixed) centre, the origin of W.
  const double s = world.room.half_size_m;
  const std::vector<Point2> room{{-s, -s}, {s, -s}, {s, s}, {-s, s}};
  cv::polylines(bgr, std::vector<std::vector<cv::Point>>{paint.Fixed(room)}, true,
                style.room_wall_bgr, 3, cv::LINE_AA, kShiftBits);

  for (const Box& box : world.room.ClutterBoxes()) {
    paint.Polygon(FootprintCorners(box), ToBgr(box.colour), Darker(ToBgr(box.colour)));
  }

  const std::vector<Point2> wedge =
      DrawFovWedge(world, parts, X_WM, X_WK, others_W, map, style, bgr);

  paint.Polyline(child_trail_W, style.trail_bgr, 2);

  // Platform first: the walls stand on its sides.
  for (const Box* box : {&parts.platform, &parts.left_wall, &parts.right_wall, &parts.body}) {
    paint.Polygon(BoxCornersIn(X_WM, *box), ToBgr(box->colour), style.outline_bgr);
  }
  // The wedge's outline over the platform (the camera sees over it), ending on her outline:
  // close to the station, where the fill lies under the platform, it shows what is seen.
  if (!wedge.empty()) {
    std::vector<Point2> closed = wedge;
    closed.push_back(wedge.front());
    paint.Polyline(closed, style.fov_bgr, 1);
  }

  // The benchmark seen from above: H_GS across the entry axis at Ih. Seen by the child
  // (looking along +x of M) the upper-left block is red, so red is on the +y side.
  {
    const double half_m = world.benchmark.width_m / 2.0;
    const Point2 ih_W = Transform(X_WM, {parts.ih_x_m, parts.ih_y_m});
    const Point2 left_W = Transform(X_WM, {parts.ih_x_m, parts.ih_y_m + half_m});
    const Point2 right_W = Transform(X_WM, {parts.ih_x_m, parts.ih_y_m - half_m});
    const int thickness_px =
        std::clamp(static_cast<int>(std::lround(0.015 / map.metres_per_pixel)), 2, 6);
    paint.Line(ih_W, left_W, ToBgr(world.benchmark.red), thickness_px);
    paint.Line(ih_W, right_W, ToBgr(world.benchmark.green), thickness_px);
  }

  const Box child_box = ChildBox(world.child, X_WK);
  paint.Polygon(FootprintCorners(child_box), ToBgr(child_box.colour), style.outline_bgr);
  // The heading arrow starts at the camera (the front), leaving the body's colour visible.
  {
    const Pose2 X_WCam = Compose(X_WK, CameraGroundInChild(world.child));
    const double arrow_m = std::max(0.6 * world.child.length_m, 12.0 * map.metres_per_pixel);
    const Point2 tip_W = Transform(X_WCam, {arrow_m, 0.0});
    cv::arrowedLine(bgr, ToFixed(map.ToPixel({X_WCam.x_m, X_WCam.y_m})),
                    ToFixed(map.ToPixel(tip_W)), style.outline_bgr, 2, cv::LINE_AA, kShiftBits,
                    0.35);
  }

  // Caption strip at the top, scale note at the bottom.
  const double text_scale = TextScale(map.width_px);
  const int strip_px = CaptionStripPx(style, map.width_px);
  if (strip_px > 0) {
    cv::rectangle(bgr, cv::Rect(0, 0, map.width_px, strip_px), cv::Scalar(255, 255, 255),
                  cv::FILLED);
    DrawText(style.caption, {6, strip_px - static_cast<int>(strip_px * 0.3)}, text_scale,
             style.text_bgr, bgr);
  }
  char scale_note[64];
  std::snprintf(scale_note, sizeof scale_note, "grid %.2g m", style.grid_spacing_m);
  DrawText(scale_note, {6, map.height_px - 8}, text_scale * 0.9, style.text_bgr, bgr);
}

}  // namespace mdock::sim
