// Fuzz target: the time and odometry conversions the robots apply to what they receive, on
// any doubles (NaN, infinities, 2^31 s and beyond, negative times). Checked: stamps are
// well formed (nanoseconds below 1e9) and ordered as the times are, up to 2106; a stamp
// read back is within a nanosecond; headings wrap into (-pi, pi]; an odometry increment
// between poses within 1e12 m is finite and its turn wrapped.
#include <cmath>
#include <cstdint>
#include <cstring>

#include "fuzz_input.hpp"
#include "mdock/transport/codec.hpp"
#include "mdock/util/angles.hpp"

namespace {

using mdock::fuzz::Check;
using namespace mdock::transport;

constexpr double kLastSecond = 4294967295.0;  // the last second an unsigned stamp holds

void Times(double a_s, double b_s, std::int32_t sec, std::uint32_t nanosec) {
  const auto ta = TimeFromSeconds(a_s), tb = TimeFromSeconds(b_s);
  Check(ta.nanosec < 1000000000u && tb.nanosec < 1000000000u, "a stamp's nanoseconds >= 1e9");
  const double ra = SecondsFromTime(ta), rb = SecondsFromTime(tb);
  Check(std::isfinite(ra) && ra >= 0.0, "a stamp that reads back negative or not finite");
  if (a_s > 0.0 && a_s < kLastSecond) {
    Check(std::fabs(ra - a_s) <= 1e-9 + 1e-15 * a_s, "a stamp does not read back its time");
  }
  if (std::isfinite(a_s) && std::isfinite(b_s) && a_s <= b_s) {
    Check(ra <= rb, "stamps out of the order of their times");
  }
  builtin_interfaces_msg_dds__Time_ any{};
  any.sec = sec;
  any.nanosec = nanosec;  // a sender's, possibly >= 1e9
  Check(std::isfinite(SecondsFromTime(any)), "a received stamp reads as not finite");
}

void Odometry(const PlanarOdometry& from, const PlanarOdometry& to, double qx, double qy, double qz,
              double qw) {
  nav_msgs_msg_dds__Odometry_ w = WireFromOdometry(to, 1.0);
  w.pose.pose.orientation.x = qx;  // any quaternion a sender puts there
  w.pose.pose.orientation.y = qy;
  w.pose.pose.orientation.z = qz;
  w.pose.pose.orientation.w = qw;
  const PlanarOdometry read = OdometryFromWire(w);
  double distance_m = 0.0, yaw_rad = 0.0;
  OdometryIncrement(from, read, &distance_m, &yaw_rad);
  // Within 1e12 m and rad: beyond that even a difference of two poses may overflow.
  const auto plausible = [](double x) { return std::fabs(x) <= 1e12; };
  if (plausible(from.x_m) && plausible(from.y_m) && plausible(from.yaw_rad) &&
      plausible(read.x_m) && plausible(read.y_m) && std::isfinite(read.yaw_rad)) {
    Check(std::isfinite(distance_m), "an increment between finite poses is not finite");
    Check(yaw_rad > -mdock::util::kPi && yaw_rad <= mdock::util::kPi, "a turn not wrapped");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mdock::fuzz::FuzzInput in(data, size);
  const double a_s = in.Number(5e9), b_s = in.Number(5e9);
  const auto sec = static_cast<std::int32_t>(in.U32());
  Times(a_s, b_s, sec, in.U32());
  const double angle = in.Double();
  const double wrapped = mdock::util::WrapToPi(angle);
  if (std::isfinite(angle)) {
    Check(wrapped > -mdock::util::kPi && wrapped <= mdock::util::kPi, "WrapToPi out of range");
  }
  PlanarOdometry from, to;
  from.x_m = in.Number(100);
  from.y_m = in.Number(100);
  from.yaw_rad = in.Number(10);
  to.x_m = in.Number(100);
  to.y_m = in.Number(100);
  to.yaw_rad = in.Number(10);
  to.v_mps = in.Number(2);
  to.omega_radps = in.Number(4);
  const double qx = in.Number(1), qy = in.Number(1), qz = in.Number(1), qw = in.Number(1);
  Odometry(from, to, qx, qy, qz, qw);
  return 0;
}
