#include "opencv_baseline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

namespace mdock::bench {
namespace {

struct Blob {
  const std::vector<cv::Point>* contour;
  double area;
  cv::Point2d centroid;
};

// The `keep` largest blobs (by area) of at least min_area pixels.
void LargestBlobs(const std::vector<std::vector<cv::Point>>& contours, std::size_t keep,
                  std::vector<Blob>& out) {
  const double min_area = 4.0;
  for (const auto& c : contours) {
    const cv::Moments m = cv::moments(c);
    if (m.m00 < min_area) continue;
    out.push_back(Blob{&c, m.m00, cv::Point2d(m.m10 / m.m00, m.m01 / m.m00)});
  }
  std::sort(out.begin(), out.end(), [](const Blob& a, const Blob& b) { return a.area > b.area; });
  if (out.size() > keep) out.resize(keep);
}

cv::Point2d NearestVertex(const std::vector<cv::Point>& contour, const cv::Point2d& p) {
  double best = std::numeric_limits<double>::infinity();
  cv::Point2d nearest = p;
  for (const cv::Point& q : contour) {
    const double d = (q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y);
    if (d < best) {
      best = d;
      nearest = cv::Point2d(q.x, q.y);
    }
  }
  return nearest;
}

}  // namespace

HsvCrossing OpenCvHsvBaseline::Find(const cv::Mat& bgr) {
  // OpenCV's hue runs 0..180: red wraps around 0, green sits near 60.
  cv::cvtColor(bgr, hsv_, cv::COLOR_BGR2HSV);
  cv::inRange(hsv_, cv::Scalar(0, 90, 45), cv::Scalar(12, 255, 255), red_lo_);
  cv::inRange(hsv_, cv::Scalar(168, 90, 45), cv::Scalar(180, 255, 255), red_hi_);
  cv::bitwise_or(red_lo_, red_hi_, red_);
  cv::inRange(hsv_, cv::Scalar(40, 90, 45), cv::Scalar(85, 255, 255), green_);
  // An opening removes speckle and splits the two red (and two green) squares, which
  // touch at the crossing.
  if (kernel_.empty()) kernel_ = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  cv::morphologyEx(red_, red_, cv::MORPH_OPEN, kernel_);
  cv::morphologyEx(green_, green_, cv::MORPH_OPEN, kernel_);
  red_contours_.clear();
  green_contours_.clear();
  cv::findContours(red_, red_contours_, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  cv::findContours(green_, green_contours_, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);

  std::vector<Blob> red, green;
  LargestBlobs(red_contours_, 6, red);
  LargestBlobs(green_contours_, 6, green);
  HsvCrossing out;
  out.red_blobs = static_cast<int>(red.size());
  out.green_blobs = static_cast<int>(green.size());
  if (red.empty() || green.empty()) return out;

  // The 2x2 checker among the blobs: two red and two green of similar size whose
  // diagonals (red centroid to red centroid, green to green) cross near their midpoints.
  // Other red and green things in the scene rarely fit. Without such a four, the two
  // largest of each colour.
  std::vector<const Blob*> chosen;
  double best_score = 1e9;
  for (std::size_t i = 0; i < red.size(); ++i) {
    for (std::size_t j = i + 1; j < red.size(); ++j) {
      for (std::size_t k = 0; k < green.size(); ++k) {
        for (std::size_t l = k + 1; l < green.size(); ++l) {
          const cv::Point2d dr = red[j].centroid - red[i].centroid;
          const cv::Point2d dg = green[l].centroid - green[k].centroid;
          const double lr = std::hypot(dr.x, dr.y), lg = std::hypot(dg.x, dg.y);
          if (lr <= 0 || lg <= 0 || lr > 2 * lg || lg > 2 * lr) continue;
          if (std::fabs(dr.dot(dg)) > 0.5 * lr * lg) continue;  // diagonals about perpendicular
          const cv::Point2d mid_gap =
              0.5 * (red[i].centroid + red[j].centroid - green[k].centroid - green[l].centroid);
          const double gap = std::hypot(mid_gap.x, mid_gap.y) / std::min(lr, lg);
          const double areas[4] = {red[i].area, red[j].area, green[k].area, green[l].area};
          const double amin = *std::min_element(areas, areas + 4);
          const double amax = *std::max_element(areas, areas + 4);
          if (gap > 0.2 || amax > 4 * amin) continue;
          const double score = gap + 0.05 * std::log(amax / amin);
          if (score < best_score) {
            best_score = score;
            chosen = {&red[i], &red[j], &green[k], &green[l]};
          }
        }
      }
    }
  }
  if (chosen.empty()) {
    for (std::size_t i = 0; i < red.size() && i < 2; ++i) chosen.push_back(&red[i]);
    for (std::size_t i = 0; i < green.size() && i < 2; ++i) chosen.push_back(&green[i]);
  }

  // First guess: the mean of the blob centroids. Then each square's corner nearest the
  // guess, averaged, a few times: the squares meet at the crossing.
  cv::Point2d p(0, 0);
  for (const Blob* b : chosen) p += b->centroid;
  p *= 1.0 / static_cast<double>(chosen.size());
  for (int iteration = 0; iteration < 3; ++iteration) {
    cv::Point2d q(0, 0);
    for (const Blob* b : chosen) q += NearestVertex(*b->contour, p);
    p = q * (1.0 / static_cast<double>(chosen.size()));
  }
  out.found = true;
  out.point = p;
  return out;
}

}  // namespace mdock::bench
