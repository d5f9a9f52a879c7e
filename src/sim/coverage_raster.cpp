#include "coverage_raster.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace mdock::sim::detail {
namespace {

// Sutherland-Hodgman against one half-plane, kept where `inside(p) >= 0`; `inside` is
// affine, so the crossing is found by interpolating it.
template <typename Inside>
void ClipHalfPlane(const std::vector<Vertex2>& in, std::vector<Vertex2>& out, Inside inside) {
  out.clear();
  const std::size_t n = in.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vertex2& p = in[k];
    const Vertex2& q = in[(k + 1) % n];
    const double dp = inside(p), dq = inside(q);
    if (dp >= 0.0) out.push_back(p);
    if ((dp >= 0.0) != (dq >= 0.0)) {
      const double t = dp / (dp - dq);
      out.push_back({p.u_px + t * (q.u_px - p.u_px), p.v_px + t * (q.v_px - p.v_px)});
    }
  }
}

// Integral of clamp(x, 0, 1) from -inf to t.
inline double RampIntegral(double t) {
  if (t <= 0.0) return 0.0;
  if (t >= 1.0) return t - 0.5;
  return 0.5 * t * t;
}

inline std::uint8_t ToByte(float x) { return static_cast<std::uint8_t>(x + 0.5f); }

inline void Blend(std::uint8_t* p, const ColourBgr& c, float a) {
  p[0] = ToByte(p[0] + a * (c.b - p[0]));
  p[1] = ToByte(p[1] + a * (c.g - p[1]));
  p[2] = ToByte(p[2] + a * (c.r - p[2]));
}

}  // namespace

CoverageRaster::CoverageRaster(int max_width_px) {
  clip_a_.reserve(64);
  clip_b_.reserve(64);
  spans_.reserve(64);
  EnsureWidth(max_width_px);
}

void CoverageRaster::EnsureWidth(int width_px) {
  const std::size_t w = static_cast<std::size_t>(std::max(width_px, 0)) + 2;
  if (cover_left_.size() < w) {
    cover_left_.resize(w);
    cover_right_.resize(w);
    solid_row_.resize(3 * w);
  }
}

void CoverageRaster::FillConvex(const Vertex2* vertices, int count, const ColourBgr& colour,
                                cv::Mat& bgr) {
  if (count < 3 || bgr.type() != CV_8UC3) return;
  const int width = bgr.cols, height = bgr.rows;
  EnsureWidth(width);

  // Shift by half a pixel so that pixel i covers [i, i + 1], then clip to the image.
  clip_a_.clear();
  for (int k = 0; k < count; ++k)
    clip_a_.push_back({vertices[k].u_px + 0.5, vertices[k].v_px + 0.5});
  const double w = width, h = height;
  ClipHalfPlane(clip_a_, clip_b_, [](const Vertex2& p) { return p.u_px; });
  ClipHalfPlane(clip_b_, clip_a_, [w](const Vertex2& p) { return w - p.u_px; });
  ClipHalfPlane(clip_a_, clip_b_, [](const Vertex2& p) { return p.v_px; });
  ClipHalfPlane(clip_b_, clip_a_, [h](const Vertex2& p) { return h - p.v_px; });
  const std::vector<Vertex2>& poly = clip_a_;
  const std::size_t n = poly.size();
  if (n < 3) return;

  double area2 = 0.0, y_min = poly[0].v_px, y_max = poly[0].v_px;
  for (std::size_t k = 0; k < n; ++k) {
    const Vertex2& p = poly[k];
    const Vertex2& q = poly[(k + 1) % n];
    area2 += p.u_px * q.v_px - q.u_px * p.v_px;
    y_min = std::min(y_min, p.v_px);
    y_max = std::max(y_max, p.v_px);
  }
  if (std::fabs(area2) < 1e-12) return;
  // With v down and positive area, the edges running down (v increasing) bound the right.
  const bool down_is_right = area2 > 0.0;

  const std::uint8_t solid[3] = {ToByte(colour.b), ToByte(colour.g), ToByte(colour.r)};
  bool solid_row_ready = false;

  const int row_first = std::max(0, static_cast<int>(std::floor(y_min)));
  const int row_last = std::min(height - 1, static_cast<int>(std::ceil(y_max)) - 1);
  for (int row = row_first; row <= row_last; ++row) {
    const double top = std::max<double>(row, y_min);
    const double bottom = std::min<double>(row + 1, y_max);
    const double strip = bottom - top;  // the polygon's height inside this row
    if (strip <= 1e-12) continue;

    // Each chain's integral F(i) = int over the strip of clamp(x(y) - i, 0, 1) dy is the
    // strip height left of its zone, 0 right of it, computed inside it; coverage of pixel
    // i is F_right(i) - F_left(i).
    int zone_begin[2], zone_end[2];
    std::vector<float>* cover[2] = {&cover_left_, &cover_right_};
    for (int side = 0; side < 2; ++side) {
      spans_.clear();
      double x_lo = 1e300, x_hi = -1e300;
      for (std::size_t k = 0; k < n; ++k) {
        const Vertex2& p = poly[k];
        const Vertex2& q = poly[(k + 1) % n];
        if (p.v_px == q.v_px) continue;
        const bool is_right = (q.v_px > p.v_px) == down_is_right;
        if (is_right != (side == 1)) continue;
        const Vertex2& a = p.v_px < q.v_px ? p : q;  // upper end
        const Vertex2& b = p.v_px < q.v_px ? q : p;
        const double y0 = std::max(a.v_px, top), y1 = std::min(b.v_px, bottom);
        if (y1 <= y0) continue;
        const double slope = (b.u_px - a.u_px) / (b.v_px - a.v_px);
        const double x0 = a.u_px + (y0 - a.v_px) * slope;
        const double x1 = a.u_px + (y1 - a.v_px) * slope;
        spans_.push_back({x0, x1, y1 - y0});
        x_lo = std::min({x_lo, x0, x1});
        x_hi = std::max({x_hi, x0, x1});
      }
      if (spans_.empty()) {  // cannot happen for a closed polygon; be safe
        zone_begin[side] = zone_end[side] = side == 0 ? 0 : width;
        continue;
      }
      const int zb = std::max(0, static_cast<int>(std::floor(x_lo)));
      const int ze = std::min(width, std::max(zb, static_cast<int>(std::ceil(x_hi))));
      zone_begin[side] = zb;
      zone_end[side] = ze;
      float* f = cover[side]->data();
      for (int i = zb; i < ze; ++i) {
        double sum = 0.0;
        for (const Span& s : spans_) {
          const double t0 = s.x_top - i, t1 = s.x_bottom - i;
          const double dt = t1 - t0;
          if (std::fabs(dt) < 1e-7) {
            sum += s.dy * std::clamp(0.5 * (t0 + t1), 0.0, 1.0);
          } else {
            sum += s.dy * (RampIntegral(t1) - RampIntegral(t0)) / dt;
          }
        }
        f[i - zb] = static_cast<float>(sum);
      }
    }

    std::uint8_t* row_ptr = bgr.ptr<std::uint8_t>(row);
    const float strip_f = static_cast<float>(strip);
    const int lb = zone_begin[0], le = zone_end[0], rb = zone_begin[1], re = zone_end[1];
    auto edge_pixel = [&](int i) {
      const float fl = i < lb ? strip_f : (i >= le ? 0.0f : cover_left_[i - lb]);
      const float fr = i < rb ? strip_f : (i >= re ? 0.0f : cover_right_[i - rb]);
      const float c = fr - fl;
      if (c <= 1.0f / 512.0f) return;
      std::uint8_t* p = row_ptr + 3 * i;
      if (c >= 1.0f - 1.0f / 512.0f) {
        p[0] = solid[0], p[1] = solid[1], p[2] = solid[2];
      } else {
        Blend(p, colour, c);
      }
    };
    const int first = lb, last = std::max(le, re);  // pixels [first, last) may be touched
    const int inner_begin = le, inner_end = rb;     // both chains' integrals are constant here
    if (inner_begin >= inner_end) {
      for (int i = first; i < last; ++i) edge_pixel(i);
      continue;
    }
    for (int i = first; i < inner_begin; ++i) edge_pixel(i);
    if (strip >= 1.0 - 1e-9) {
      if (!solid_row_ready) {
        for (int i = 0; i < width; ++i) std::memcpy(&solid_row_[3 * i], solid, 3);
        solid_row_ready = true;
      }
      std::memcpy(row_ptr + 3 * inner_begin, solid_row_.data(),
                  3 * static_cast<std::size_t>(inner_end - inner_begin));
    } else {
      for (int i = inner_begin; i < inner_end; ++i) Blend(row_ptr + 3 * i, colour, strip_f);
    }
    for (int i = inner_end; i < last; ++i) edge_pixel(i);
  }
}

}  // namespace mdock::sim::detail
