// The robots' proximity rings in the simulator: each beam is a ray cast against the true
// footprints (boxes), read with Gaussian noise. The mother's ring sees the children (her
// own parts are behind her sensors); a child's ring sees the mother's body and walls, the
// other children, the clutter and the room's walls.
#pragma once

#include <vector>

#include "mdock/config/team_spec.hpp"
#include "mdock/robot/messages.hpp"
#include "mdock/sim/world.hpp"
#include "mdock/util/random.hpp"

namespace mdock::sim {

// Distance along the ray from origin_W at direction_rad (in W) to the footprint of box
// (given in its parent frame P, at X_WP); +infinity when the ray misses it. 0 when the
// origin is inside.
double RayToBoxM(const Point2& origin_W, double direction_rad, const Box& box, const Pose2& X_WP);

// Distance along the ray from a point inside the square room [-s, s]^2 to its walls.
double RayToRoomWallM(const Point2& origin_W, double direction_rad, double half_size_m);

// The footprint of a child (length x width, centred on its origin) in its own frame K.
Box ChildFootprintBox(const config::ChildSpec& child);

// The mother's ring: from her centre, the range to the nearest child footprint per beam.
robot::RangeScan MotherRingScan(const config::RangeRingSpec& ring, const Pose2& X_WM,
                                const config::ChildSpec& child,
                                const std::vector<Pose2>& children_W, util::Random& noise);

// Child `self`'s ring: per beam, its footprint's clearance to the nearest obstacle.
robot::RangeScan ChildRingScan(const config::RangeRingSpec& ring, const config::ChildSpec& child,
                               std::size_t self, const std::vector<Pose2>& children_W,
                               const MotherParts& mother, const Pose2& X_WM,
                               const std::vector<Box>& clutter_W, double room_half_size_m,
                               util::Random& noise);

}  // namespace mdock::sim
