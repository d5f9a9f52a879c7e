// Physical contact and "on the platform", judged on the true footprints (Boost.Geometry).
#pragma once

#include <vector>

#include "mdock/sim/world.hpp"

namespace mdock::sim {

enum class ContactPart { kNone, kBody, kLeftWall, kRightWall, kRoomWall, kClutter };
const char* ToString(ContactPart part);

// The world's obstacles in their own frames, ready for repeated queries.
class CollisionModel {
 public:
  CollisionModel(const WorldSpec& world, const MotherParts& parts);

  // The first part the child's footprint (at X_WK) overlaps, with the mother at X_WM.
  // Touching counts as contact.
  ContactPart FirstContact(const Pose2& X_WK, const Pose2& X_WM) const;

  // The child's whole footprint lies on the platform.
  bool OnPlatform(const Pose2& X_WK, const Pose2& X_WM) const;

  // The child's footprint overlaps the mother's footprint (body, station walls or
  // platform): a start pose there is impossible.
  bool OverlapsMother(const Pose2& X_WK, const Pose2& X_WM) const;

  // Distance from a point of the floor to the mother's footprint (body, walls and
  // platform); 0 inside it.
  double DistanceToMother(const Point2& p_W, const Pose2& X_WM) const;

  // Two children's footprints (at X_WA, X_WB) overlap or touch; and the distance between
  // them (0 when they do).
  bool ChildrenTouch(const Pose2& X_WA, const Pose2& X_WB) const;
  double DistanceBetweenChildren(const Pose2& X_WA, const Pose2& X_WB) const;

  // The child's footprint corners in W.
  std::vector<Point2> ChildFootprint(const Pose2& X_WK) const;

 private:
  Box child_;
  MotherParts parts_;
  std::vector<Box> clutter_W_;
  double room_half_size_m_ = 0.0;
};

}  // namespace mdock::sim
