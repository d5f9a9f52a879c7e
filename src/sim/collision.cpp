#include "mdock/sim/collision.hpp"

// GCC 12 reports a false -Wmaybe-uninitialized inside Boost.Geometry's rescale policy.
#if defined(__GNUC__) && !defined(__clang__)  // clang has no such warning
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include <algorithm>
#include <cmath>

namespace mdock::sim {

namespace bg = boost::geometry;

namespace {

using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint, /*clockwise=*/false>;

BgPolygon PolygonOf(const std::vector<Point2>& corners) {
  BgPolygon poly;
  for (const Point2& p : corners) bg::append(poly.outer(), BgPoint(p.x_m, p.y_m));
  bg::append(poly.outer(), BgPoint(corners.front().x_m, corners.front().y_m));
  return poly;
}

// The box's footprint in W when its parent frame is at X_WP.
BgPolygon FootprintInWorld(const Box& box, const Pose2& X_WP) {
  std::vector<Point2> corners = FootprintCorners(box);
  for (Point2& p : corners) p = Transform(X_WP, p);
  return PolygonOf(corners);
}

}  // namespace

const char* ToString(ContactPart part) {
  switch (part) {
    case ContactPart::kNone: return "none";
    case ContactPart::kBody: return "mother_body";
    case ContactPart::kLeftWall: return "left_wall";
    case ContactPart::kRightWall: return "right_wall";
    case ContactPart::kRoomWall: return "room_wall";
    case ContactPart::kClutter: return "clutter";
  }
  return "?";
}

CollisionModel::CollisionModel(const WorldSpec& world, const MotherParts& parts)
    : parts_(parts),
      clutter_W_(world.room.ClutterBoxes()),
      room_half_size_m_(world.room.half_size_m) {
  child_.length_m = world.child.length_m;
  child_.width_m = world.child.width_m;
}

std::vector<Point2> CollisionModel::ChildFootprint(const Pose2& X_WK) const {
  std::vector<Point2> corners = FootprintCorners(child_);
  for (Point2& p : corners) p = Transform(X_WK, p);
  return corners;
}

ContactPart CollisionModel::FirstContact(const Pose2& X_WK, const Pose2& X_WM) const {
  const std::vector<Point2> corners = ChildFootprint(X_WK);
  for (const Point2& p : corners) {
    if (std::abs(p.x_m) >= room_half_size_m_ || std::abs(p.y_m) >= room_half_size_m_) {
      return ContactPart::kRoomWall;
    }
  }
  const BgPolygon child = PolygonOf(corners);
  if (bg::intersects(child, FootprintInWorld(parts_.body, X_WM))) return ContactPart::kBody;
  if (bg::intersects(child, FootprintInWorld(parts_.left_wall, X_WM)))
    return ContactPart::kLeftWall;
  if (bg::intersects(child, FootprintInWorld(parts_.right_wall, X_WM)))
    return ContactPart::kRightWall;
  for (const Box& box : clutter_W_) {
    if (bg::intersects(child, FootprintInWorld(box, Pose2{}))) return ContactPart::kClutter;
  }
  return ContactPart::kNone;
}

bool CollisionModel::OnPlatform(const Pose2& X_WK, const Pose2& X_WM) const {
  return bg::within(PolygonOf(ChildFootprint(X_WK)), FootprintInWorld(parts_.platform, X_WM));
}

bool CollisionModel::OverlapsMother(const Pose2& X_WK, const Pose2& X_WM) const {
  const BgPolygon child = PolygonOf(ChildFootprint(X_WK));
  return bg::intersects(child, FootprintInWorld(parts_.body, X_WM)) ||
         bg::intersects(child, FootprintInWorld(parts_.left_wall, X_WM)) ||
         bg::intersects(child, FootprintInWorld(parts_.right_wall, X_WM)) ||
         bg::intersects(child, FootprintInWorld(parts_.platform, X_WM));
}

bool CollisionModel::ChildrenTouch(const Pose2& X_WA, const Pose2& X_WB) const {
  return bg::intersects(PolygonOf(ChildFootprint(X_WA)), PolygonOf(ChildFootprint(X_WB)));
}

double CollisionModel::DistanceBetweenChildren(const Pose2& X_WA, const Pose2& X_WB) const {
  return bg::distance(PolygonOf(ChildFootprint(X_WA)), PolygonOf(ChildFootprint(X_WB)));
}

double CollisionModel::DistanceToMother(const Point2& p_W, const Pose2& X_WM) const {
  const BgPoint p(p_W.x_m, p_W.y_m);
  double d = bg::distance(p, FootprintInWorld(parts_.body, X_WM));
  for (const Box* part : {&parts_.left_wall, &parts_.right_wall, &parts_.platform}) {
    d = std::min(d, static_cast<double>(bg::distance(p, FootprintInWorld(*part, X_WM))));
  }
  return d;
}

}  // namespace mdock::sim
