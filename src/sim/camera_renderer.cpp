#include "mdock/sim/camera_renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "coverage_raster.hpp"
#include "mdock/sim/camera_pose.hpp"

// Occlusion. Every object but the room is convex (a box, or the flat benchmark plate), and
// the objects do not interpenetrate. If a plane separates objects A and B and the camera
// is on B's side, every ray from the camera to a point of B stays on that side, so A can
// never hide B: drawing A before B is correct wherever they overlap in the image. For the
// boxes used here (upright, and the vertical plate) a separating plane, when there is
// one, is always among the objects' own face planes: by the separating axis theorem the
// candidate axes are the face normals and the cross products of edge directions, and with
// only vertical and horizontal edges those products are face normals again. So for every
// pair whose image rectangles overlap we look for a face plane of either with the other
// entirely outside it, which gives a "draw before" constraint, and draw in a topological
// order of the constraints (farthest first among the free ones; a cycle, which disjoint
// upright boxes can in principle form, falls back to the farthest remaining object).
// The plate hangs in the U of body and walls: the body's rear plane separates it from
// the body, each wall's inner plane from that wall, the platform's top plane from the
// platform, so it is hidden exactly when the geometry hides it. The room (floor and the
// inner faces of its four walls) encloses everything and the camera, so it can hide
// nothing and is drawn first.

namespace mdock::sim {
namespace {

using detail::ColourBgr;
using detail::Vertex2;
using Eigen::Vector3d;

constexpr double kNearPlaneM = 0.01;  // clip polygons to z_C >= 1 cm before projecting
// Noise: a tile of deterministic standard normals, scaled to the frame's sigma (rounded to
// 8-bit units, as a camera's would be) once per new sigma; each image row reads it at an
// offset drawn from the frame seed and the row. 256 KiB stays in the L2 cache, so adding
// the noise costs about one pass over the image.
constexpr std::size_t kNoiseTileBytes = std::size_t{1} << 18;

struct Plane {  // n . p <= d inside the object
  Vector3d n;
  double d;
};

struct Face {
  std::array<int, 4> index;  // into the solid's vertices
  Vector3d normal;           // outward, in the solid's frame
  Rgb colour;
};

enum class Frame : std::uint8_t { kWorld, kMother, kMoving };

struct Solid {
  Frame frame = Frame::kWorld;
  std::vector<Vector3d> vertices;  // in the solid's frame
  std::vector<Face> faces;         // drawn in this order (coplanar decals after their base)
  std::vector<Plane> planes;       // separating-plane candidates, the solid inside
};

// One projected, clipped polygon ready to fill.
struct Polygon {
  int first = 0, count = 0;  // into Impl::vertices2
  ColourBgr colour;
};

struct SolidFrame {             // per-frame state of one solid
  std::vector<Vector3d> world;  // its vertices in W
  std::vector<Plane> planes;    // in W
  int first_polygon = 0, polygon_count = 0;
  Polygon silhouette;  // drawn under the faces of a box (count 0: none)
  double u_min = 0, u_max = 0, v_min = 0, v_max = 0;  // image bounding box of its polygons
  double distance_m = 0;
};

Solid BoxSolid(const Box& box, Frame frame) {
  Solid s;
  s.frame = frame;
  const std::vector<Point2> corners = FootprintCorners(box);  // counter-clockwise
  for (double z : {box.z_min_m, box.z_max_m}) {
    for (const Point2& c : corners) s.vertices.emplace_back(c.x_m, c.y_m, z);
  }
  const double c = std::cos(box.X_PB.yaw_rad), sn = std::sin(box.X_PB.yaw_rad);
  // Footprint edge k runs from corner k to k + 1; corners start at (-x, -y), so edge 0 is
  // the -y side, 1 the +x side, 2 the +y side, 3 the -x side.
  const Vector3d side_normals[4] = {{sn, -c, 0}, {c, sn, 0}, {-sn, c, 0}, {-c, -sn, 0}};
  for (int k = 0; k < 4; ++k) {
    const int k1 = (k + 1) % 4;
    s.faces.push_back({{k, k1, k1 + 4, k + 4}, side_normals[k], box.colour});
  }
  s.faces.push_back({{4, 5, 6, 7}, Vector3d::UnitZ(), box.colour});
  s.faces.push_back({{3, 2, 1, 0}, -Vector3d::UnitZ(), box.colour});
  for (const Face& f : s.faces)
    s.planes.push_back({f.normal, f.normal.dot(s.vertices[f.index[0]])});
  return s;
}

// The plate facing -x of M at x = ih_x, with the checker on it: red TL, green TR, green BL,
// red BR as seen facing it (the viewer's right is -y of M). The checker is drawn red whole
// and the greens over it, so its inner borders blend red with green only.
Solid PlateSolid(const WorldSpec& world, const MotherParts& parts) {
  const BenchmarkSpec& b = world.benchmark;
  Solid s;
  s.frame = Frame::kMother;
  const double x = parts.ih_x_m, yc = parts.ih_y_m, zc = parts.ih_z_m;
  const double hw = b.width_m / 2.0, hh = b.height_m / 2.0, m = b.plate_margin_m;
  auto rect = [&](double y0, double y1, double z0, double z1, Rgb colour) {
    const int base = static_cast<int>(s.vertices.size());
    s.vertices.emplace_back(x, yc + y0, zc + z0);
    s.vertices.emplace_back(x, yc + y1, zc + z0);
    s.vertices.emplace_back(x, yc + y1, zc + z1);
    s.vertices.emplace_back(x, yc + y0, zc + z1);
    s.faces.push_back({{base, base + 1, base + 2, base + 3}, -Vector3d::UnitX(), colour});
  };
  rect(-hw - m, hw + m, -hh - m, hh + m, b.plate);  // first: its corners are the plate's
  rect(-hw, hw, -hh, hh, b.red);
  rect(-hw, 0.0, 0.0, hh, b.green);  // top right (-y)
  rect(0.0, hw, -hh, 0.0, b.green);  // bottom left (+y)
  s.planes.push_back({-Vector3d::UnitX(), -x});
  s.planes.push_back({Vector3d::UnitX(), x});
  return s;
}

// The floor and the inner faces of the four walls, seen from inside.
Solid RoomSolid(const RoomSpec& room) {
  Solid s;
  const double a = room.half_size_m, h = room.wall_height_m;
  s.vertices = {{-a, -a, 0}, {a, -a, 0}, {a, a, 0}, {-a, a, 0},
                {-a, -a, h}, {a, -a, h}, {a, a, h}, {-a, a, h}};
  s.faces.push_back({{0, 1, 2, 3}, Vector3d::UnitZ(), room.floor_colour});
  s.faces.push_back({{0, 1, 5, 4}, Vector3d::UnitY(), room.wall_colour});   // y = -a
  s.faces.push_back({{1, 2, 6, 5}, -Vector3d::UnitX(), room.wall_colour});  // x = +a
  s.faces.push_back({{2, 3, 7, 6}, -Vector3d::UnitY(), room.wall_colour});  // y = +a
  s.faces.push_back({{3, 0, 4, 7}, Vector3d::UnitX(), room.wall_colour});   // x = -a
  return s;
}

// Lambert-like: a soft light mostly from above, so faces of different orientation differ
// a little (vertical faces 0.73-0.87, horizontal 0.99).
double Shade(const Vector3d& normal_W) {
  static const Vector3d kLight = Vector3d(0.3, 0.2, 1.0).normalized();
  return 0.8 + 0.2 * normal_W.dot(kLight);
}

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

struct CameraRenderer::Impl {
  geometry::CameraIntrinsics camera;
  Solid room;
  std::vector<Solid> solids;  // the mother's parts (plate at kPlate), then the clutter
  static constexpr int kPlate = 1;
  Rgb background;  // above the walls

  // Per-frame scratch, sized once.
  std::vector<SolidFrame> frames;
  std::vector<Vertex2> vertices2;
  std::vector<Polygon> polygons;
  std::vector<Vector3d> clip_a, clip_b;
  std::vector<Vertex2> hull_in;
  std::vector<std::uint8_t> before;  // before[a * n + b]: a must be drawn before b
  std::vector<int> indegree, order, visible;
  std::vector<std::uint8_t> done;
  detail::CoverageRaster raster;
  cv::Mat blur_scratch;
  std::vector<float> noise_unit;          // standard normals
  std::vector<std::int8_t> noise_scaled;  // times noise_sigma, rounded, clamped to +-127
  double noise_scaled_sigma = -1.0;
  cv::Rect plate_rect;

  // The other robots (Frame::kMoving, after the clutter): their poses and whether they are
  // drawn at all (set before each Render).
  std::size_t first_moving = 0;
  std::vector<Pose2> moving_W;
  std::vector<std::uint8_t> moving_shown;

  Impl(const WorldSpec& world, const geometry::CameraIntrinsics& intrinsics,
       const std::vector<Box>& moving)
      : camera(intrinsics), raster(intrinsics.width_px) {
    const MotherParts parts = BuildMotherParts(world);
    room = RoomSolid(world.room);
    solids.push_back(BoxSolid(parts.body, Frame::kMother));
    solids.push_back(PlateSolid(world, parts));
    solids.push_back(BoxSolid(parts.platform, Frame::kMother));
    solids.push_back(BoxSolid(parts.left_wall, Frame::kMother));
    solids.push_back(BoxSolid(parts.right_wall, Frame::kMother));
    for (const Box& box : world.room.ClutterBoxes()) solids.push_back(BoxSolid(box, Frame::kWorld));
    first_moving = solids.size();
    for (const Box& box : moving) solids.push_back(BoxSolid(box, Frame::kMoving));
    moving_W.resize(moving.size());
    moving_shown.assign(moving.size(), 0);
    const Rgb& w = world.room.wall_colour;
    background = {static_cast<std::uint8_t>(w.r * 0.6), static_cast<std::uint8_t>(w.g * 0.6),
                  static_cast<std::uint8_t>(w.b * 0.6)};

    const std::size_t n = solids.size();
    frames.resize(n);
    std::size_t faces = room.faces.size();
    for (std::size_t i = 0; i < n; ++i) {
      frames[i].world.resize(solids[i].vertices.size());
      frames[i].planes.resize(solids[i].planes.size());
      faces += solids[i].faces.size();
    }
    // A quad clipped by the near plane keeps at most 5 vertices (the rasterizer clips to
    // the image in its own buffers).
    vertices2.reserve(faces * 5 * 2);  // and as much again for the silhouettes
    polygons.reserve(faces);
    clip_a.reserve(16);
    clip_b.reserve(16);
    hull_in.reserve(64);
    before.resize(n * n);
    indegree.resize(n);
    done.resize(n);
    order.reserve(n);
    visible.reserve(n);
    blur_scratch.create(camera.height_px, camera.width_px, CV_8UC3);

    // The noise tile: SplitMix64 and Box-Muller, so it is the same on every platform.
    const std::size_t tile_bytes =
        std::max(kNoiseTileBytes, std::size_t{12} * static_cast<std::size_t>(camera.width_px));
    noise_unit.resize(tile_bytes);
    noise_scaled.resize(tile_bytes);
    std::uint64_t state = 0x6D646F636B2D6E73ull;  // "mdock-ns"
    constexpr double kTwoPi = 6.283185307179586;
    for (std::size_t i = 0; i < noise_unit.size(); i += 2) {
      state = SplitMix64(state);
      const double u1 = (static_cast<double>(state >> 11) + 1.0) / 9007199254740993.0;  // (0, 1]
      state = SplitMix64(state);
      const double u2 = static_cast<double>(state >> 11) / 9007199254740992.0;
      const double r = std::sqrt(-2.0 * std::log(u1));
      noise_unit[i] = static_cast<float>(r * std::cos(kTwoPi * u2));
      if (i + 1 < noise_unit.size())
        noise_unit[i + 1] = static_cast<float>(r * std::sin(kTwoPi * u2));
    }
  }

  ColourBgr Colour(const Rgb& c, const Vector3d& normal_W, const Photometry& ph) const {
    const double k = Shade(normal_W) * ph.gain;
    auto channel = [](double v) { return static_cast<float>(std::clamp(v, 0.0, 255.0)); };
    return {channel(c.b * k * ph.cast_b), channel(c.g * k * ph.cast_g),
            channel(c.r * k * ph.cast_r)};
  }

  // Clips the face (vertices in C) to z_C >= near, projects it and stores the polygon.
  // Returns false when nothing is left.
  bool AddFace(const Vector3d* corners_C, int count, const ColourBgr& colour) {
    clip_a.assign(corners_C, corners_C + count);
    clip_b.clear();
    for (std::size_t k = 0; k < clip_a.size(); ++k) {
      const Vector3d& p = clip_a[k];
      const Vector3d& q = clip_a[(k + 1) % clip_a.size()];
      const double dp = p.z() - kNearPlaneM, dq = q.z() - kNearPlaneM;
      if (dp >= 0.0) clip_b.push_back(p);
      if ((dp >= 0.0) != (dq >= 0.0)) clip_b.push_back(p + (dp / (dp - dq)) * (q - p));
    }
    if (clip_b.size() < 3) return false;
    Polygon poly;
    poly.first = static_cast<int>(vertices2.size());
    poly.count = static_cast<int>(clip_b.size());
    poly.colour = colour;
    for (const Vector3d& p : clip_b) {
      vertices2.push_back({camera.kx_px * p.x() / p.z() + camera.u0_px,
                           camera.ky_px * p.y() / p.z() + camera.v0_px});
    }
    polygons.push_back(poly);
    return true;
  }

  // Adds the front faces of `solid` (frame X_WF), returns the number of polygons added.
  int AddSolid(const Solid& solid, const Eigen::Isometry3d& X_WF, const Eigen::Isometry3d& X_CF,
               const Vector3d& camera_F, const Photometry& ph) {
    int added = 0;
    std::array<Vector3d, 4> corners_C;
    for (const Face& f : solid.faces) {
      // Front face: the camera strictly outside its plane.
      if (f.normal.dot(camera_F - solid.vertices[f.index[0]]) <= 1e-12) continue;
      for (int k = 0; k < 4; ++k) corners_C[k] = X_CF * solid.vertices[f.index[k]];
      if (AddFace(corners_C.data(), 4, Colour(f.colour, X_WF.linear() * f.normal, ph))) ++added;
    }
    return added;
  }

  // +1: a before b, -1: b before a, 0: no constraint found.
  int Constraint(int a, int b, const Vector3d& camera_W) const {
    constexpr double kTouch = 1e-9;  // touching parts (walls on the body) still separate
    for (int pass = 0; pass < 2; ++pass) {
      const SolidFrame& inner = frames[pass == 0 ? a : b];
      const SolidFrame& outer = frames[pass == 0 ? b : a];
      for (const Plane& p : inner.planes) {
        bool separates = true;
        for (const Vector3d& v : outer.world) {
          if (p.n.dot(v) < p.d - kTouch) {
            separates = false;
            break;
          }
        }
        if (!separates) continue;
        const double side = p.n.dot(camera_W) - p.d;
        if (side == 0.0) return 0;
        // The camera on the outer's side: the inner one cannot hide it, draw inner first.
        const int inner_first = side > 0.0 ? 1 : -1;
        return pass == 0 ? inner_first : -inner_first;
      }
    }
    return 0;
  }

  static bool Overlap(const SolidFrame& a, const SolidFrame& b) {
    return a.u_max >= b.u_min && b.u_max >= a.u_min && a.v_max >= b.v_min && b.v_max >= a.v_min;
  }

  void DrawOrder(const Vector3d& camera_W) {
    const int n = static_cast<int>(solids.size());
    visible.clear();
    for (int i = 0; i < n; ++i) {
      if (frames[i].polygon_count > 0) visible.push_back(i);
    }
    std::fill(before.begin(), before.end(), std::uint8_t{0});
    std::fill(indegree.begin(), indegree.end(), 0);
    std::fill(done.begin(), done.end(), std::uint8_t{0});
    for (std::size_t x = 0; x < visible.size(); ++x) {
      for (std::size_t y = x + 1; y < visible.size(); ++y) {
        const int a = visible[x], b = visible[y];
        if (!Overlap(frames[a], frames[b])) continue;  // cannot hide one another
        const int c = Constraint(a, b, camera_W);
        if (c > 0) before[a * n + b] = 1, ++indegree[b];
        if (c < 0) before[b * n + a] = 1, ++indegree[a];
      }
    }
    order.clear();
    for (std::size_t step = 0; step < visible.size(); ++step) {
      int pick = -1, fallback = -1;
      for (int i : visible) {
        if (done[i]) continue;
        if (fallback < 0 || frames[i].distance_m > frames[fallback].distance_m) fallback = i;
        if (indegree[i] == 0 && (pick < 0 || frames[i].distance_m > frames[pick].distance_m))
          pick = i;
      }
      if (pick < 0) pick = fallback;  // a cycle: farthest first
      done[pick] = 1;
      order.push_back(pick);
      for (int j : visible) {
        if (before[pick * n + j]) --indegree[j];
      }
    }
  }

  // The convex hull of the solid's projected faces (its silhouette: the image of a convex
  // solid cut by the near plane is convex), filled under the faces in their mean colour.
  // Without it, a pixel on an edge between two faces covering c and 1 - c of it would
  // keep (1 - c) c of what lies behind (the plate could show through a wall's edge).
  void AddSilhouette(SolidFrame& f) {
    f.silhouette.count = 0;
    if (f.polygon_count < 2) return;
    hull_in.clear();
    float b = 0, g = 0, r = 0;
    for (int p = f.first_polygon; p < f.first_polygon + f.polygon_count; ++p) {
      for (int k = polygons[p].first; k < polygons[p].first + polygons[p].count; ++k)
        hull_in.push_back(vertices2[k]);
      b += polygons[p].colour.b, g += polygons[p].colour.g, r += polygons[p].colour.r;
    }
    const float n = static_cast<float>(f.polygon_count);
    std::sort(hull_in.begin(), hull_in.end(), [](const Vertex2& x, const Vertex2& y) {
      return x.u_px < y.u_px || (x.u_px == y.u_px && x.v_px < y.v_px);
    });
    // Andrew's monotone chain, appended to vertices2.
    const int first = static_cast<int>(vertices2.size());
    auto cross = [](const Vertex2& o, const Vertex2& a, const Vertex2& c) {
      return (a.u_px - o.u_px) * (c.v_px - o.v_px) - (a.v_px - o.v_px) * (c.u_px - o.u_px);
    };
    for (int pass = 0; pass < 2; ++pass) {
      const int chain_start = static_cast<int>(vertices2.size());
      for (std::size_t k = 0; k < hull_in.size(); ++k) {
        const Vertex2& p = pass == 0 ? hull_in[k] : hull_in[hull_in.size() - 1 - k];
        while (static_cast<int>(vertices2.size()) >= chain_start + 2 &&
               cross(vertices2[vertices2.size() - 2], vertices2.back(), p) <= 0.0) {
          vertices2.pop_back();
        }
        vertices2.push_back(p);
      }
      vertices2.pop_back();  // the last point starts the other chain
    }
    f.silhouette = {first, static_cast<int>(vertices2.size()) - first, {b / n, g / n, r / n}};
  }

  void Fill(const Polygon& p, cv::Mat& bgr) {
    raster.FillConvex(&vertices2[p.first], p.count, p.colour, bgr);
  }

  void AddNoise(double sigma, std::uint64_t frame_seed, cv::Mat& bgr) {
    if (sigma != noise_scaled_sigma) {
      for (std::size_t i = 0; i < noise_unit.size(); ++i) {
        noise_scaled[i] =
            static_cast<std::int8_t>(std::clamp(std::lround(noise_unit[i] * sigma), -127L, 127L));
      }
      noise_scaled_sigma = sigma;
    }
    const int row_bytes = bgr.cols * 3;
    const std::uint64_t span = noise_scaled.size() - static_cast<std::size_t>(row_bytes);
    const std::uint64_t frame_key = SplitMix64(frame_seed);
    for (int v = 0; v < bgr.rows; ++v) {
      std::uint8_t* p = bgr.ptr<std::uint8_t>(v);
      const std::int8_t* n =
          noise_scaled.data() + SplitMix64(frame_key + static_cast<std::uint64_t>(v)) % span;
      for (int i = 0; i < row_bytes; ++i) {  // saturating; vectorizes
        const int value = p[i] + n[i];
        p[i] = static_cast<std::uint8_t>(value < 0 ? 0 : (value > 255 ? 255 : value));
      }
    }
  }

  void Render(const Eigen::Isometry3d& X_WC, const Pose2& X_WM, const Photometry& ph,
              std::uint64_t frame_seed, cv::Mat& bgr) {
    bgr.create(camera.height_px, camera.width_px, CV_8UC3);
    const Eigen::Isometry3d X_CW = X_WC.inverse();
    const Eigen::Isometry3d X_WM3 = ToIsometry3(X_WM);
    const Vector3d camera_W = X_WC.translation();
    vertices2.clear();
    polygons.clear();

    // The room first: it hides nothing.
    const Rgb& bg = background;
    bgr.setTo(cv::Scalar(std::clamp(bg.b * ph.gain * ph.cast_b, 0.0, 255.0),
                         std::clamp(bg.g * ph.gain * ph.cast_g, 0.0, 255.0),
                         std::clamp(bg.r * ph.gain * ph.cast_r, 0.0, 255.0)));
    const int room_polygons = AddSolid(room, Eigen::Isometry3d::Identity(), X_CW, camera_W, ph);
    for (int i = 0; i < room_polygons; ++i) Fill(polygons[i], bgr);

    const Eigen::Isometry3d X_CM = X_CW * X_WM3;
    const Vector3d camera_M = X_WM3.inverse() * camera_W;
    for (std::size_t i = 0; i < solids.size(); ++i) {
      const Solid& s = solids[i];
      SolidFrame& f = frames[i];
      const bool in_mother = s.frame == Frame::kMother;
      f.first_polygon = static_cast<int>(polygons.size());
      Eigen::Isometry3d X_WF = in_mother ? X_WM3 : Eigen::Isometry3d::Identity();
      if (s.frame == Frame::kMoving) {
        const std::size_t m = i - first_moving;
        if (!moving_shown[m]) {
          f.polygon_count = 0;
          continue;
        }
        X_WF = ToIsometry3(moving_W[m]);
        f.polygon_count = AddSolid(s, X_WF, X_CW * X_WF, X_WF.inverse() * camera_W, ph);
      } else {
        f.polygon_count =
            AddSolid(s, X_WF, in_mother ? X_CM : X_CW, in_mother ? camera_M : camera_W, ph);
      }
      if (f.polygon_count == 0) continue;
      if (static_cast<int>(i) != kPlate) AddSilhouette(f);  // the plate's faces nest, one plane
      Vector3d lo = Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
      for (std::size_t k = 0; k < s.vertices.size(); ++k) {
        f.world[k] = X_WF * s.vertices[k];
        lo = lo.cwiseMin(f.world[k]);
        hi = hi.cwiseMax(f.world[k]);
      }
      f.distance_m = (0.5 * (lo + hi) - camera_W).norm();
      for (std::size_t k = 0; k < s.planes.size(); ++k) {
        const Vector3d n = X_WF.linear() * s.planes[k].n;
        f.planes[k] = {n, s.planes[k].d + n.dot(X_WF.translation())};
      }
      f.u_min = f.v_min = std::numeric_limits<double>::infinity();
      f.u_max = f.v_max = -f.u_min;
      for (int p = f.first_polygon; p < f.first_polygon + f.polygon_count; ++p) {
        for (int k = polygons[p].first; k < polygons[p].first + polygons[p].count; ++k) {
          f.u_min = std::min(f.u_min, vertices2[k].u_px);
          f.u_max = std::max(f.u_max, vertices2[k].u_px);
          f.v_min = std::min(f.v_min, vertices2[k].v_px);
          f.v_max = std::max(f.v_max, vertices2[k].v_px);
        }
      }
    }

    DrawOrder(camera_W);
    for (std::size_t k = 0; k < order.size(); ++k) {
      const int i = order[k];
      // The underlay matters only over another object (over the room a face edge would
      // blend grey wall into itself); it is skipped elsewhere, as it costs a fill.
      bool over_another = false;
      for (std::size_t j = 0; j < k && !over_another; ++j)
        over_another = Overlap(frames[order[j]], frames[i]);
      if (over_another && frames[i].silhouette.count >= 3) Fill(frames[i].silhouette, bgr);
      for (int p = frames[i].first_polygon; p < frames[i].first_polygon + frames[i].polygon_count;
           ++p) {
        Fill(polygons[p], bgr);
      }
    }

    // The plate's image rectangle (its first face holds the plate's corners).
    plate_rect = cv::Rect();
    const cv::Rect image(0, 0, camera.width_px, camera.height_px);
    const SolidFrame& plate = frames[kPlate];
    if (plate.polygon_count > 0) {
      const Polygon& p = polygons[plate.first_polygon];
      double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
      for (int k = p.first; k < p.first + p.count; ++k) {
        u0 = std::min(u0, vertices2[k].u_px), u1 = std::max(u1, vertices2[k].u_px);
        v0 = std::min(v0, vertices2[k].v_px), v1 = std::max(v1, vertices2[k].v_px);
      }
      u0 = std::clamp(u0, -1.0, camera.width_px + 1.0),
      u1 = std::clamp(u1, -1.0, camera.width_px + 1.0);
      v0 = std::clamp(v0, -1.0, camera.height_px + 1.0),
      v1 = std::clamp(v1, -1.0, camera.height_px + 1.0);
      const int x0 = static_cast<int>(std::floor(u0)), y0 = static_cast<int>(std::floor(v0));
      plate_rect = cv::Rect(x0, y0, static_cast<int>(std::ceil(u1)) + 1 - x0,
                            static_cast<int>(std::ceil(v1)) + 1 - y0) &
                   image;
    }

    // Blur where it changes what the detector measures: the benchmark plate, with 3 sigma
    // around it. Blurring the whole frame would cost about 0.5 ms (OpenCV, one core) and
    // only soften edges the detector ignores; the clutter stays sharp, the harder case for
    // false positives.
    if (ph.blur_sigma_px > 0.0 && !plate_rect.empty()) {
      const int margin = static_cast<int>(std::ceil(3.0 * ph.blur_sigma_px)) + 1;
      const cv::Rect region =
          cv::Rect(plate_rect.x - margin, plate_rect.y - margin, plate_rect.width + 2 * margin,
                   plate_rect.height + 2 * margin) &
          image;
      cv::Mat dst = blur_scratch(region);  // a view of a buffer of the image's size: no allocation
      cv::GaussianBlur(bgr(region), dst, cv::Size(0, 0), ph.blur_sigma_px, ph.blur_sigma_px,
                       cv::BORDER_REPLICATE);
      dst.copyTo(bgr(region));
    }
    if (ph.noise_sigma > 0.0) AddNoise(ph.noise_sigma, frame_seed, bgr);
  }
};

CameraRenderer::CameraRenderer(const WorldSpec& world, const geometry::CameraIntrinsics& camera,
                               const std::vector<Box>& moving)
    : impl_(std::make_unique<Impl>(world, camera, moving)) {}

void CameraRenderer::SetMovingPoses(const std::vector<Pose2>& X_WB,
                                    const std::vector<bool>& shown) {
  for (std::size_t m = 0; m < impl_->moving_W.size(); ++m) {
    impl_->moving_shown[m] = m < X_WB.size() && m < shown.size() && shown[m];
    if (m < X_WB.size()) impl_->moving_W[m] = X_WB[m];
  }
}
CameraRenderer::~CameraRenderer() = default;
CameraRenderer::CameraRenderer(CameraRenderer&&) noexcept = default;
CameraRenderer& CameraRenderer::operator=(CameraRenderer&&) noexcept = default;

void CameraRenderer::Render(const Eigen::Isometry3d& X_WC, const Pose2& X_WM,
                            const Photometry& photometry, std::uint64_t frame_seed, cv::Mat& bgr) {
  impl_->Render(X_WC, X_WM, photometry, frame_seed, bgr);
}

const geometry::CameraIntrinsics& CameraRenderer::intrinsics() const { return impl_->camera; }

cv::Rect CameraRenderer::last_plate_rect() const { return impl_->plate_rect; }

}  // namespace mdock::sim
