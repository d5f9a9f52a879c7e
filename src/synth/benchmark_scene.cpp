#include "mdock/synth/benchmark_scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "plate_warp.hpp"
#include "random.hpp"

namespace mdock::synth {

using detail::MixSeed;
using detail::Random;

const char* ToString(Decoy decoy) {
  switch (decoy) {
    case Decoy::kNone: return "none";
    case Decoy::kSwappedChecker: return "swapped_checker";
    case Decoy::kHalvesLeftRight: return "halves_left_right";
    case Decoy::kHalvesTopBottom: return "halves_top_bottom";
    case Decoy::kStripesVertical: return "stripes_vertical";
    case Decoy::kStripesHorizontal: return "stripes_horizontal";
  }
  return "unknown";
}

const char* ToString(Background background) {
  switch (background) {
    case Background::kFloor: return "floor";
    case Background::kWall: return "wall";
    case Background::kClutter: return "clutter";
    case Background::kRoom: return "room";
  }
  return "unknown";
}

// ---------------------------------------------------------------------------------------
// Geometry

cv::Matx33d PlateToImage(const SceneSpec& spec) {
  const double f = spec.focal_px > 0 ? spec.focal_px : static_cast<double>(spec.width_px);
  const double pu = 0.5 * (spec.width_px - 1);  // principal point at the image centre
  const double pv = 0.5 * (spec.height_px - 1);
  // The checker is 2 plate units wide: at depth z0 a fronto-parallel plate images it
  // 2 f / z0 = checker_width_px wide.
  const double z0 = 2.0 * f / std::max(spec.checker_width_px, 1e-6);
  const cv::Vec3d t((spec.centre_u_px - pu) * z0 / f, (spec.centre_v_px - pv) * z0 / f, z0);
  const double cr = std::cos(spec.roll_rad), sr = std::sin(spec.roll_rad);
  const double cp = std::cos(spec.pitch_rad), sp = std::sin(spec.pitch_rad);
  const double cy = std::cos(spec.yaw_rad), sy = std::sin(spec.yaw_rad);
  const cv::Matx33d rz(cr, -sr, 0, sr, cr, 0, 0, 0, 1);
  const cv::Matx33d rx(1, 0, 0, 0, cp, -sp, 0, sp, cp);
  const cv::Matx33d ry(cy, 0, sy, 0, 1, 0, -sy, 0, cy);
  const cv::Matx33d r = rz * rx * ry;
  const cv::Matx33d k(f, 0, pu, 0, f, pv, 0, 0, 1);
  const cv::Matx33d rt(r(0, 0), r(0, 1), t[0], r(1, 0), r(1, 1), t[1], r(2, 0), r(2, 1), t[2]);
  return k * rt;
}

cv::Point2d ProjectPlatePoint(const cv::Matx33d& h, double x, double y) {
  const cv::Vec3d p = h * cv::Vec3d(x, y, 1.0);
  return {p[0] / p[2], p[1] / p[2]};
}

GroundTruth ComputeGroundTruth(const SceneSpec& spec) {
  GroundTruth g;
  g.present = spec.with_benchmark && spec.decoy == Decoy::kNone;
  g.plate_to_image = PlateToImage(spec);
  const cv::Matx33d& h = g.plate_to_image;
  const cv::Point2d c = ProjectPlatePoint(h, 0, 0);
  const cv::Point2d l = ProjectPlatePoint(h, -1, 0);
  const cv::Point2d r = ProjectPlatePoint(h, 1, 0);
  const cv::Point2d t = ProjectPlatePoint(h, 0, -1);
  const cv::Point2d b = ProjectPlatePoint(h, 0, 1);
  g.uh_px = c.x;
  g.vh_px = c.y;
  // H_GS images to a straight line, so its slope at Ih is that of its two ends.
  g.kh = (r.y - l.y) / (r.x - l.x);
  // Likewise the vertical border x = 0, as du/dv.
  g.kv = (b.x - t.x) / (b.y - t.y);
  g.su_px = std::fabs(r.x - l.x);
  // Border directions at Ih (the derivative of the homography there).
  const cv::Point2d dh = ProjectPlatePoint(h, 1e-4, 0) - ProjectPlatePoint(h, -1e-4, 0);
  const cv::Point2d dv = ProjectPlatePoint(h, 0, 1e-4) - ProjectPlatePoint(h, 0, -1e-4);
  g.max_border_tilt_rad =
      std::max(std::fabs(std::atan2(dh.y, dh.x)), std::fabs(std::atan2(dv.x, dv.y)));
  g.min_half_border_px = std::min(
      {std::fabs(c.x - l.x), std::fabs(r.x - c.x), std::fabs(c.y - t.y), std::fabs(b.y - c.y)});
  double margin = 1e300;
  for (int i = 0; i < 4; ++i) {
    const double x = (i & 1) ? kPlateHalfSize : -kPlateHalfSize;
    const double y = (i & 2) ? kPlateHalfSize : -kPlateHalfSize;
    const cv::Vec3d q = h * cv::Vec3d(x, y, 1.0);
    if (q[2] <= 0) {
      margin = -1e300;  // behind the camera
      break;
    }
    const cv::Point2d p(q[0] / q[2], q[1] / q[2]);
    // Pixel-index coordinates: the frame spans [-0.5, W - 0.5] x [-0.5, H - 0.5].
    margin = std::min(
        {margin, p.x + 0.5, spec.width_px - 0.5 - p.x, p.y + 0.5, spec.height_px - 0.5 - p.y});
  }
  g.plate_margin_px = margin;
  return g;
}

std::string Describe(const SceneSpec& s) {
  constexpr double kDeg = 57.29577951308232;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%dx%d bench=%d decoy=%s centre=(%.2f,%.2f) width=%.1f roll=%.1f yaw=%.1f "
                "pitch=%.1f gain=%.2f cast=(%.2f,%.2f,%.2f) blur=%.2f noise=%.2f jpeg=%d bg=%s "
                "distractors=%d seed=%llu",
                s.width_px, s.height_px, s.with_benchmark ? 1 : 0, ToString(s.decoy), s.centre_u_px,
                s.centre_v_px, s.checker_width_px, s.roll_rad * kDeg, s.yaw_rad * kDeg,
                s.pitch_rad * kDeg, s.gain, s.cast_r, s.cast_g, s.cast_b, s.blur_sigma_px,
                s.noise_sigma, s.jpeg_quality,
                ToString(static_cast<Background>(
                    ((s.background % kNumBackgrounds) + kNumBackgrounds) % kNumBackgrounds)),
                s.num_distractors, static_cast<unsigned long long>(s.seed));
  return buf;
}

namespace {

// Independent random streams of one frame, so that e.g. moving the benchmark leaves the
// background as it was.
enum Stream : std::uint64_t { kBackground = 1, kDistractors, kPlate, kLighting, kNoise };

// ---------------------------------------------------------------------------------------
// Colours (BGR, 0..255)

// (The random draws below are separate statements: the order in which a function's
// arguments are evaluated is unspecified, and the frames must not depend on the compiler.)

cv::Scalar Bgr(double r, double g, double b) { return cv::Scalar(b, g, r); }

// Uniform in a box of RGB colours.
cv::Scalar RandomBgr(Random& rng, double r_lo, double r_hi, double g_lo, double g_hi, double b_lo,
                     double b_hi) {
  const double r = rng.Uniform(r_lo, r_hi);
  const double g = rng.Uniform(g_lo, g_hi);
  const double b = rng.Uniform(b_lo, b_hi);
  return Bgr(r, g, b);
}

cv::Point RandomPoint(Random& rng, int u_lo, int u_hi, int v_lo, int v_hi) {
  const int u = rng.Int(u_lo, u_hi);
  const int v = rng.Int(v_lo, v_hi);
  return {u, v};
}

// A muted colour: channels within +-4 % of a grey level. Under the strongest colour cast of
// the corpus (1.15 / 0.85) no channel then exceeds another by the detector's 1.5 ratio, so
// the scenery is never red or green itself: the red and green in a frame are the
// benchmark, the decoys and the distractors.
cv::Scalar MutedColour(Random& rng, double lo, double hi) {
  const double level = rng.Uniform(lo, hi);
  return RandomBgr(rng, 0.96 * level, 1.04 * level, 0.96 * level, 1.04 * level, 0.96 * level,
                   1.04 * level);
}

// Brightness jitter: the same offset on every channel, plus a tint of at most 1.5 %.
cv::Scalar ShadeJitter(Random& rng, const cv::Scalar& c, double amount) {
  const double d = rng.Uniform(-amount, amount);
  cv::Scalar out;
  for (int i = 0; i < 3; ++i) {
    out[i] = std::clamp((c[i] + d) * rng.Uniform(0.985, 1.015), 0.0, 255.0);
  }
  return out;
}

// Printed reds and greens of varied shades (not pure), for the benchmark and distractors.
cv::Scalar BenchmarkRed(Random& rng) { return RandomBgr(rng, 185, 215, 25, 45, 30, 50); }
cv::Scalar BenchmarkGreen(Random& rng) { return RandomBgr(rng, 30, 50, 155, 185, 50, 70); }
cv::Scalar DistractorRed(Random& rng) {
  switch (rng.Int(0, 3)) {
    case 0: return BenchmarkRed(rng);
    case 1: return RandomBgr(rng, 120, 160, 15, 35, 20, 40);    // maroon
    case 2: return RandomBgr(rng, 210, 240, 60, 90, 40, 70);    // scarlet
    default: return RandomBgr(rng, 200, 235, 90, 120, 20, 50);  // orange
  }
}
cv::Scalar DistractorGreen(Random& rng) {
  switch (rng.Int(0, 3)) {
    case 0: return BenchmarkGreen(rng);
    case 1: return RandomBgr(rng, 20, 40, 100, 130, 30, 50);    // dark
    case 2: return RandomBgr(rng, 90, 120, 190, 220, 40, 70);   // lime
    default: return RandomBgr(rng, 30, 60, 160, 190, 90, 115);  // teal
  }
}

// Smooth random field in [-1, 1]-ish (std about 1): Gaussian noise on a coarse grid, resized.
cv::Mat SmoothNoise(cv::Size size, double cell_u, double cell_v, cv::RNG& rng) {
  const int cw = std::max(2, static_cast<int>(std::ceil(size.width / cell_u)) + 1);
  const int ch = std::max(2, static_cast<int>(std::ceil(size.height / cell_v)) + 1);
  cv::Mat coarse(ch, cw, CV_32FC1);
  rng.fill(coarse, cv::RNG::NORMAL, 0.0, 1.0);
  cv::Mat fine;
  cv::resize(coarse, fine, size, 0, 0, cv::INTER_CUBIC);
  return fine;
}

// Adds amplitude * field (single channel) to every channel of a CV_32FC3 image.
void AddField(cv::Mat& img, const cv::Mat& field, double amplitude) {
  cv::Mat f3;
  cv::Mat planes[] = {field, field, field};
  cv::merge(planes, 3, f3);
  cv::scaleAdd(f3, amplitude, img, img);
}

// ---------------------------------------------------------------------------------------
// Backgrounds

cv::Mat FillGradient(cv::Size size, const cv::Scalar& a, const cv::Scalar& b, double angle) {
  cv::Mat img(size, CV_32FC3);
  const double dx = std::cos(angle), dy = std::sin(angle);
  const double half = 0.5 * (std::fabs(dx) * size.width + std::fabs(dy) * size.height);
  for (int v = 0; v < size.height; ++v) {
    auto* row = img.ptr<cv::Vec3f>(v);
    for (int u = 0; u < size.width; ++u) {
      const double s =
          ((u - 0.5 * size.width) * dx + (v - 0.5 * size.height) * dy) / (2 * half) + 0.5;
      for (int c = 0; c < 3; ++c) row[u][c] = static_cast<float>(a[c] + (b[c] - a[c]) * s);
    }
  }
  return img;
}

void DrawFloor(cv::Mat& img, cv::Rect area, Random& rng, cv::RNG& cvrng) {
  cv::Mat roi = img(area);
  const cv::Scalar base = MutedColour(rng, 80, 190);
  roi.setTo(base);
  if (rng.Chance(0.5)) {
    // Planks: horizontal bands of slightly different shades, with grain and dark seams.
    int v = -rng.Int(0, 30);
    while (v < area.height) {
      const int h = rng.Int(18, 55);
      const cv::Rect band(0, std::max(v, 0), area.width,
                          std::min(v + h, area.height) - std::max(v, 0));
      if (band.height > 0) roi(band).setTo(ShadeJitter(rng, base, 14));
      if (v + h < area.height) {
        cv::line(roi, cv::Point(0, v + h), cv::Point(area.width, v + h), base * 0.6, 1,
                 cv::LINE_AA);
      }
      v += h;
    }
    AddField(roi, SmoothNoise(area.size(), 40, 3, cvrng), 7.0);
  } else {
    // Tiles with grout lines.
    const int tile = rng.Int(40, 110);
    const int ou = rng.Int(0, tile - 1), ov = rng.Int(0, tile - 1);
    for (int v = -ov; v < area.height; v += tile) {
      for (int u = -ou; u < area.width; u += tile) {
        cv::rectangle(roi, cv::Rect(u, v, tile, tile), ShadeJitter(rng, base, 8), cv::FILLED);
      }
    }
    const cv::Scalar grout = ShadeJitter(rng, base * rng.Uniform(0.55, 1.25), 5);
    for (int v = -ov; v < area.height; v += tile) {
      cv::line(roi, cv::Point(0, v), cv::Point(area.width, v), grout, 2, cv::LINE_AA);
    }
    for (int u = -ou; u < area.width; u += tile) {
      cv::line(roi, cv::Point(u, 0), cv::Point(u, area.height), grout, 2, cv::LINE_AA);
    }
    AddField(roi, SmoothNoise(area.size(), 25, 25, cvrng), 5.0);
  }
  AddField(roi, SmoothNoise(area.size(), 1.5, 1.5, cvrng), 3.0);  // fine grain
}

void DrawWall(cv::Mat& img, cv::Rect area, Random& rng, cv::RNG& cvrng, bool baseboard) {
  cv::Mat roi = img(area);
  const cv::Scalar a = MutedColour(rng, 130, 230);
  const cv::Scalar b = ShadeJitter(rng, a * rng.Uniform(0.65, 1.0), 6);
  FillGradient(area.size(), a, b, rng.Uniform(0, 6.283185307179586)).copyTo(roi);
  // A few fixtures: frames, switches, a door edge.
  const int fixtures = rng.Int(0, 4);
  for (int i = 0; i < fixtures; ++i) {
    const int w = rng.Int(10, std::max(11, area.width / 4));
    const int h = rng.Int(10, std::max(11, area.height / 3));
    const cv::Point at = RandomPoint(rng, -w / 2, area.width - w / 2, -h / 2, area.height - h / 2);
    const cv::Rect r(at.x, at.y, w, h);
    const cv::Scalar c = MutedColour(rng, 60, 220);
    if (rng.Chance(0.5)) {
      cv::rectangle(roi, r, c, cv::FILLED, cv::LINE_AA);
    } else {
      cv::rectangle(roi, r, c, rng.Int(2, 6), cv::LINE_AA);
    }
  }
  if (baseboard) {
    const int h = rng.Int(area.height / 14, area.height / 7);
    cv::rectangle(roi, cv::Rect(0, area.height - h, area.width, h), MutedColour(rng, 50, 150),
                  cv::FILLED);
  }
  AddField(roi, SmoothNoise(area.size(), 60, 60, cvrng), 4.0);
  AddField(roi, SmoothNoise(area.size(), 1.5, 1.5, cvrng), 2.0);
}

void DrawClutter(cv::Mat& img, Random& rng, cv::RNG& cvrng) {
  img.setTo(MutedColour(rng, 70, 200));
  const int n = rng.Int(25, 70);
  const int w = img.cols, h = img.rows;
  for (int i = 0; i < n; ++i) {
    cv::Scalar c = MutedColour(rng, 30, 240);
    if (rng.Chance(0.15)) {
      // Some saturated colours that stay neither red nor green under any cast of the
      // corpus: blue, yellow (red ~ green), purple (blue >= red), cyan (blue >= green).
      switch (rng.Int(0, 3)) {
        case 0: c = RandomBgr(rng, 30, 70, 60, 110, 150, 220); break;
        case 1: c = RandomBgr(rng, 190, 215, 190, 215, 30, 70); break;
        case 2: c = RandomBgr(rng, 110, 140, 50, 80, 150, 180); break;
        default: c = RandomBgr(rng, 40, 70, 150, 180, 185, 215); break;
      }
    }
    const cv::Point p = RandomPoint(rng, -20, w + 20, -20, h + 20);
    const int s = rng.Int(8, std::max(9, std::min(w, h) / 4));
    switch (rng.Int(0, 4)) {
      case 0:
        cv::rectangle(img, cv::Rect(p.x, p.y, s, rng.Int(6, s * 2)), c, cv::FILLED, cv::LINE_AA);
        break;
      case 1: cv::circle(img, p, s / 2, c, cv::FILLED, cv::LINE_AA); break;
      case 2: {
        const int minor = rng.Int(3, s);
        const double angle = rng.Uniform(0, 180);
        cv::ellipse(img, p, cv::Size(s / 2 + 1, minor), angle, 0, 360, c, cv::FILLED, cv::LINE_AA);
      } break;
      case 3: {
        const cv::Point q = p + RandomPoint(rng, -2 * s, 2 * s, -2 * s, 2 * s);
        const int thickness = rng.Int(1, 6);
        cv::line(img, p, q, c, thickness, cv::LINE_AA);
      } break;
      default: {
        const cv::Point q = p + RandomPoint(rng, -s, s, -s, s);
        const cv::Point t = p + RandomPoint(rng, -s, s, -s, s);
        const std::vector<cv::Point> tri{p, q, t};
        cv::fillConvexPoly(img, tri, c, cv::LINE_AA);
      }
    }
  }
  AddField(img, SmoothNoise(img.size(), 80, 80, cvrng), 6.0);
  AddField(img, SmoothNoise(img.size(), 1.5, 1.5, cvrng), 2.5);
}

cv::Mat RenderBackground(const SceneSpec& spec) {
  Random rng(MixSeed(spec.seed, kBackground));
  cv::RNG cvrng(MixSeed(spec.seed, kBackground + 100));
  cv::Mat img(spec.height_px, spec.width_px, CV_32FC3);
  const cv::Rect all(0, 0, spec.width_px, spec.height_px);
  const int style = ((spec.background % kNumBackgrounds) + kNumBackgrounds) % kNumBackgrounds;
  switch (static_cast<Background>(style)) {
    case Background::kFloor: DrawFloor(img, all, rng, cvrng); break;
    case Background::kWall: DrawWall(img, all, rng, cvrng, rng.Chance(0.7)); break;
    case Background::kClutter: DrawClutter(img, rng, cvrng); break;
    case Background::kRoom: {
      const int horizon = static_cast<int>(spec.height_px * rng.Uniform(0.3, 0.65));
      DrawWall(img, cv::Rect(0, 0, spec.width_px, horizon), rng, cvrng, false);
      DrawFloor(img, cv::Rect(0, horizon, spec.width_px, spec.height_px - horizon), rng, cvrng);
      cv::line(img, cv::Point(0, horizon), cv::Point(spec.width_px, horizon),
               MutedColour(rng, 30, 90), rng.Int(2, 8));
      // A soft shadow on the floor.
      cv::Mat shade(img.size(), CV_32FC1, cv::Scalar(0));
      const cv::Point centre = RandomPoint(rng, 0, spec.width_px, horizon, spec.height_px);
      const cv::Point axes =
          RandomPoint(rng, 40, spec.width_px / 2 + 41, 15, spec.height_px / 5 + 16);
      cv::ellipse(shade, centre, cv::Size(axes.x, axes.y), 0, 0, 360, cv::Scalar(1), cv::FILLED);
      cv::GaussianBlur(shade, shade, cv::Size(0, 0), 12);
      AddField(img, shade, -rng.Uniform(15, 45));
      break;
    }
  }
  cv::Mat out;
  img.convertTo(out, CV_8UC3);
  return out;
}

// ---------------------------------------------------------------------------------------
// Distractors: red and green objects that are not a 2x2 checker.

std::vector<cv::Point> ToFixed(const std::vector<cv::Point2d>& pts, int shift) {
  std::vector<cv::Point> out;
  const double scale = static_cast<double>(1 << shift);
  for (const cv::Point2d& p : pts) {
    out.emplace_back(static_cast<int>(std::lround(p.x * scale)),
                     static_cast<int>(std::lround(p.y * scale)));
  }
  return out;
}

// Fills a polygon given in pixel-index coordinates, antialiased, sub-pixel accurate.
void FillPolygon(cv::Mat& img, const std::vector<cv::Point2d>& pts, const cv::Scalar& colour) {
  constexpr int kShift = 4;
  const std::vector<cv::Point> fixed = ToFixed(pts, kShift);
  const cv::Point* data = fixed.data();
  const int n = static_cast<int>(fixed.size());
  cv::fillPoly(img, &data, &n, 1, colour, cv::LINE_AA, kShift);
}

std::vector<cv::Point2d> Square(cv::Point2d c, double half, double angle) {
  const double ca = std::cos(angle) * half, sa = std::sin(angle) * half;
  return {{c.x - ca + sa, c.y - sa - ca},
          {c.x + ca + sa, c.y + sa - ca},
          {c.x + ca - sa, c.y + sa + ca},
          {c.x - ca - sa, c.y - sa + ca}};
}

std::vector<cv::Point2d> Rect(cv::Point2d c, double half_w, double half_h, double angle) {
  const double ca = std::cos(angle), sa = std::sin(angle);
  std::vector<cv::Point2d> out;
  const double xs[4] = {-half_w, half_w, half_w, -half_w};
  const double ys[4] = {-half_h, -half_h, half_h, half_h};
  for (int i = 0; i < 4; ++i) {
    out.emplace_back(c.x + ca * xs[i] - sa * ys[i], c.y + sa * xs[i] + ca * ys[i]);
  }
  return out;
}

struct Box {
  double u0, v0, u1, v1;
  bool Overlaps(const Box& o) const { return u0 < o.u1 && o.u0 < u1 && v0 < o.v1 && o.v0 < v1; }
};

// Draws one distractor of radius about r centred at c.
void DrawDistractor(cv::Mat& img, int kind, cv::Point2d c, double r, Random& rng) {
  const cv::Scalar red = DistractorRed(rng), green = DistractorGreen(rng);
  const bool is_red = rng.Chance(0.5);
  const cv::Scalar one = is_red ? red : green;
  const double angle = rng.Uniform(-0.6, 0.6);
  switch (kind) {
    case 0: {  // disc
      constexpr int kShift = 4;
      cv::circle(img,
                 cv::Point(static_cast<int>(std::lround(c.x * 16)),
                           static_cast<int>(std::lround(c.y * 16))),
                 static_cast<int>(std::lround(r * 16)), one, cv::FILLED, cv::LINE_AA, kShift);
      break;
    }
    case 1: {  // bar
      const double thickness = rng.Uniform(0.12, 0.35);
      const double turn = rng.Uniform(0, 3.14159);
      FillPolygon(img, Rect(c, r, r * thickness, turn), one);
      break;
    }
    case 2: {  // blob: a smooth random star-shaped polygon
      std::vector<cv::Point2d> pts;
      const double a1 = rng.Uniform(0, 0.25), a2 = rng.Uniform(0, 0.15), a3 = rng.Uniform(0, 0.1);
      const double p1 = rng.Uniform(0, 6.28), p2 = rng.Uniform(0, 6.28), p3 = rng.Uniform(0, 6.28);
      for (int i = 0; i < 48; ++i) {
        const double t = 6.283185307179586 * i / 48;
        const double rr = r * (1 + a1 * std::cos(2 * t + p1) + a2 * std::cos(3 * t + p2) +
                               a3 * std::cos(5 * t + p3));
        pts.emplace_back(c.x + rr * std::cos(t), c.y + 0.8 * rr * std::sin(t));
      }
      FillPolygon(img, pts, one);
      break;
    }
    case 3: {  // a red square next to a green square (side by side or one above the other)
      const double half = r * 0.5;
      const bool vertical = rng.Chance(0.5);
      const double ca = std::cos(angle), sa = std::sin(angle);
      const cv::Point2d d =
          vertical ? cv::Point2d(-sa * half, ca * half) : cv::Point2d(ca * half, sa * half);
      const bool red_first = rng.Chance(0.5);
      FillPolygon(img, Square(c - d, half, angle), red_first ? red : green);
      FillPolygon(img, Square(c + d, half, angle), red_first ? green : red);
      break;
    }
    case 4: {  // three blocks of the checker on a grey plate, the fourth block grey
      const double half = r * 0.5;
      const double ca = std::cos(angle), sa = std::sin(angle);
      const cv::Point2d ex(ca * half, sa * half), ey(-sa * half, ca * half);
      const int missing = rng.Int(0, 3);
      FillPolygon(img, Square(c, 1.15 * r, angle), cv::Scalar::all(rng.Uniform(150, 235)));
      const cv::Point2d centres[4] = {c - ex - ey, c + ex - ey, c - ex + ey, c + ex + ey};
      const cv::Scalar colours[4] = {red, green, green, red};
      for (int i = 0; i < 4; ++i) {
        if (i == missing) continue;
        FillPolygon(img, Square(centres[i], half, angle), colours[i]);
      }
      break;
    }
    default: {  // a disc half red, half green (split left/right or top/bottom)
      constexpr int kShift = 4;
      const cv::Point centre(static_cast<int>(std::lround(c.x * 16)),
                             static_cast<int>(std::lround(c.y * 16)));
      const int rr = static_cast<int>(std::lround(r * 16));
      const double start = rng.Chance(0.5) ? 90 : 0;
      cv::ellipse(img, centre, cv::Size(rr, rr), 0, start, start + 180, red, cv::FILLED,
                  cv::LINE_AA, kShift);
      cv::ellipse(img, centre, cv::Size(rr, rr), 0, start + 180, start + 360, green, cv::FILLED,
                  cv::LINE_AA, kShift);
      break;
    }
  }
}

void DrawDistractors(cv::Mat& img, const SceneSpec& spec, const Box* keep_out) {
  Random rng(MixSeed(spec.seed, kDistractors));
  std::vector<Box> placed;
  const double min_side = std::min(spec.width_px, spec.height_px);
  for (int i = 0; i < spec.num_distractors; ++i) {
    const int kind = rng.Int(0, 5);
    const double r = rng.LogUniform(5, std::max(6.0, 0.12 * min_side));
    for (int attempt = 0; attempt < 60; ++attempt) {
      const double cu = rng.Uniform(0, spec.width_px - 1);
      const double cv_ = rng.Uniform(0, spec.height_px - 1);
      const cv::Point2d c(cu, cv_);
      const double ext = 1.7 * r + 3;  // covers every kind at any of its turns
      const Box box{c.x - ext, c.y - ext, c.x + ext, c.y + ext};
      if (keep_out != nullptr && box.Overlaps(*keep_out)) continue;
      bool clash = false;
      for (const Box& b : placed) clash = clash || box.Overlaps(b);
      if (clash) continue;
      DrawDistractor(img, kind, c, r, rng);
      placed.push_back(box);
      break;
    }
  }
}

// ---------------------------------------------------------------------------------------
// The plate: a texture in plate coordinates, point-sampled (INTER_NEAREST) by
// warpPerspective onto a supersampled canvas, then box-filtered down (INTER_AREA).

void DrawPlate(cv::Mat& frame, const SceneSpec& spec, const cv::Matx33d& plate_to_image) {
  Random rng(MixSeed(spec.seed, kPlate));
  cv::RNG cvrng(MixSeed(spec.seed, kPlate + 100));
  const int rho = detail::PlateTexelsPerUnit(plate_to_image);
  const int n = static_cast<int>(std::lround(2 * kPlateHalfSize * rho));
  // Texel i covers plate x in [-m + i / rho, -m + (i + 1) / rho]; its centre x_i.
  const bool white = rng.Chance(0.6);
  const double plate_level = white ? rng.Uniform(205, 240) : rng.Uniform(160, 205);
  const cv::Scalar plate_colour = ShadeJitter(rng, cv::Scalar::all(plate_level), 5);
  const cv::Scalar red = BenchmarkRed(rng), green = BenchmarkGreen(rng);
  cv::Mat texture(n, n, CV_8UC3);
  for (int j = 0; j < n; ++j) {
    const double y = -kPlateHalfSize + (j + 0.5) / rho;
    auto* row = texture.ptr<cv::Vec3b>(j);
    for (int i = 0; i < n; ++i) {
      const double x = -kPlateHalfSize + (i + 0.5) / rho;
      const int p = detail::PlatePatternAt(spec.decoy, x, y);
      const cv::Scalar& c = p == 1 ? red : p == 2 ? green : plate_colour;
      row[i] = cv::Vec3b(static_cast<std::uint8_t>(c[0]), static_cast<std::uint8_t>(c[1]),
                         static_cast<std::uint8_t>(c[2]));
    }
  }
  {
    // Print texture: faint grain.
    cv::Mat grain(texture.size(), CV_16SC3);
    cvrng.fill(grain, cv::RNG::NORMAL, 0, 2.0);
    cv::Mat t16;
    texture.convertTo(t16, CV_16SC3);
    t16 += grain;
    t16.convertTo(texture, CV_8UC3);
  }
  detail::WarpPlateTexture(frame, texture, rho, plate_to_image);
}

// ---------------------------------------------------------------------------------------
// Photometry and degradations.

cv::Mat Degrade(const cv::Mat& frame, const SceneSpec& spec) {
  Random rng(MixSeed(spec.seed, kLighting));
  cv::Mat img;
  frame.convertTo(img, CV_32FC3);
  // Light: the gain and cast, times a gentle illumination gradient across the frame.
  const double gu = rng.Uniform(-0.1, 0.1), gv = rng.Uniform(-0.1, 0.1);
  const double k[3] = {spec.gain * spec.cast_b, spec.gain * spec.cast_g, spec.gain * spec.cast_r};
  for (int v = 0; v < img.rows; ++v) {
    auto* row = img.ptr<cv::Vec3f>(v);
    const double lv = gv * (v - 0.5 * img.rows) / img.rows;
    for (int u = 0; u < img.cols; ++u) {
      const double light = 1.0 + gu * (u - 0.5 * img.cols) / img.cols + lv;
      for (int c = 0; c < 3; ++c) row[u][c] = static_cast<float>(row[u][c] * k[c] * light);
    }
  }
  if (spec.blur_sigma_px > 0) {
    cv::GaussianBlur(img, img, cv::Size(0, 0), spec.blur_sigma_px, spec.blur_sigma_px,
                     cv::BORDER_REFLECT);
  }
  if (spec.noise_sigma > 0) {
    cv::RNG noise_rng(MixSeed(spec.seed, kNoise));
    cv::Mat noise(img.size(), CV_32FC3);
    noise_rng.fill(noise, cv::RNG::NORMAL, 0.0, spec.noise_sigma);
    img += noise;
  }
  cv::Mat out;
  img.convertTo(out, CV_8UC3);  // rounds and saturates
  if (spec.jpeg_quality > 0) {
    std::vector<std::uint8_t> bytes;
    cv::imencode(".jpg", out, bytes,
                 {cv::IMWRITE_JPEG_QUALITY, std::clamp(spec.jpeg_quality, 1, 100)});
    out = cv::imdecode(bytes, cv::IMREAD_COLOR);
  }
  return out;
}

}  // namespace

SyntheticFrame RenderScene(const SceneSpec& spec) {
  SyntheticFrame f;
  f.spec = spec;
  f.truth = ComputeGroundTruth(spec);
  cv::Mat frame = RenderBackground(spec);
  const bool plate = spec.with_benchmark && f.truth.plate_margin_px > -1e299;
  if (plate) {
    double u_lo = 1e300, u_hi = -1e300, v_lo = 1e300, v_hi = -1e300;
    for (int i = 0; i < 4; ++i) {
      const cv::Point2d p =
          ProjectPlatePoint(f.truth.plate_to_image, (i & 1) ? kPlateHalfSize : -kPlateHalfSize,
                            (i & 2) ? kPlateHalfSize : -kPlateHalfSize);
      u_lo = std::min(u_lo, p.x);
      u_hi = std::max(u_hi, p.x);
      v_lo = std::min(v_lo, p.y);
      v_hi = std::max(v_hi, p.y);
    }
    const Box keep_out{u_lo - 6, v_lo - 6, u_hi + 6, v_hi + 6};
    DrawDistractors(frame, spec, &keep_out);
    DrawPlate(frame, spec, f.truth.plate_to_image);
  } else {
    DrawDistractors(frame, spec, nullptr);
  }
  f.bgr = Degrade(frame, spec);
  return f;
}

}  // namespace mdock::synth
