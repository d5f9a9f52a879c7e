// A metric top-down view of the simulated world, for the video beside the child's camera:
// floor grid, room walls, clutter, the mother with her station and benchmark, the child
// with its heading and camera field of view, and the child's trail.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "mdock/sim/world.hpp"

namespace mdock::sim {

struct TopDownStyle {
  int width_px = 480;
  int height_px = 480;
  // Scale; 0 fits the mother, the child and the trail (plus margin_m) into the image.
  double metres_per_pixel = 0.0;
  // Centre of the view in W; empty centres it on what the fit covers (with a fixed
  // metres_per_pixel: on the midpoint of the mother and the child).
  std::optional<Point2> view_centre_W;
  double margin_m = 0.3;
  double min_view_extent_m = 1.5;  // auto-fit never zooms in closer than this (shorter side)
  double grid_spacing_m = 0.5;
  // The camera's horizontal half field of view; its wedge reaches as far as the camera sees
  // (FieldOfViewOutline), and at most fov_max_range_m (0: no limit but the room's walls).
  double camera_half_fov_rad = 0.4400;  // 25.2 deg: atan(319.5 / 679.1), 61 deg diagonal at 640x480
  double fov_max_range_m = 0.0;
  int fov_rays = 96;        // rays across the field of view (besides those at the mother's corners)
  double fov_alpha = 0.18;  // opacity of the wedge's fill
  // One line drawn at the top (time, states), passed in by the caller each frame.
  std::string caption;
  // BGR colours of what the world spec does not colour.
  cv::Scalar background_bgr{235, 235, 235};
  cv::Scalar grid_bgr{205, 205, 205};
  cv::Scalar room_wall_bgr{90, 90, 90};
  cv::Scalar trail_bgr{180, 90, 20};
  cv::Scalar fov_bgr{60, 160, 230};
  cv::Scalar outline_bgr{40, 40, 40};
  cv::Scalar text_bgr{20, 20, 20};
};

// Draws the scene into bgr, (re)allocated as CV_8UC3 of style.width_px x style.height_px.
// X_WM and X_WK are the mother's and the child's poses in W; the trail is the child's
// past centres in W, oldest first. others_W: more boxes in W that block the child's view
// (the other children of a team), not drawn.
void DrawTopDown(const WorldSpec& world, const MotherParts& parts, const Pose2& X_WM,
                 const Pose2& X_WK, const std::vector<Point2>& child_trail_W,
                 const TopDownStyle& style, cv::Mat& bgr, const std::vector<Box>& others_W = {});

// What the child's camera sees of the floor plan: its horizontal field of view (half angle
// half_fov_rad about its heading) at the camera's height, as rays from the camera's ground
// point, each ending where it meets something standing across that height (the mother's
// body and station walls, the clutter, others_W, the room's walls) or at max_range_m
// (0: no limit). The low platform and boxes above or below the camera do not block it.
// Returns the polygon in W: the camera's ground point, then the ray ends from the right
// edge of the view (-half_fov_rad) to the left; rays is how many cross the view evenly,
// and two more pass each corner of the mother's parts in view, so that her outline is
// followed exactly.
std::vector<Point2> FieldOfViewOutline(const WorldSpec& world, const MotherParts& parts,
                                       const Pose2& X_WM, const Pose2& X_WK, double half_fov_rad,
                                       double max_range_m, int rays,
                                       const std::vector<Box>& others_W = {});

// The mapping DrawTopDown uses: W (x right, y up) to pixel coordinates (u right, v down).
struct TopDownMapping {
  Point2 centre_W;
  double metres_per_pixel = 0.01;
  int width_px = 0;
  int height_px = 0;
  cv::Point2d ToPixel(const Point2& p_W) const;
};

// Resolves the style's scale and centre for this scene (exposed for tests and callers
// that annotate the view further).
TopDownMapping ComputeTopDownMapping(const WorldSpec& world, const MotherParts& parts,
                                     const Pose2& X_WM, const Pose2& X_WK,
                                     const std::vector<Point2>& child_trail_W,
                                     const TopDownStyle& style);

}  // namespace mdock::sim
