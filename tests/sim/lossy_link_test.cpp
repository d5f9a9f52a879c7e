#include "mdock/sim/lossy_link.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace mdock::sim {
namespace {

TEST(LossyLink, LosesAboutTheGivenFractionAndDelaysWithinBounds) {
  LossyLink<int> link(0.05, 0.0, 0.05, 42);
  std::vector<std::pair<double, int>> got;
  const double period = 1.0 / 15.0;
  for (int i = 0; i < 20000; ++i) {
    const double t = i * period;
    link.Send(t, i);
    link.Deliver(t + period * 0.999, [&](int m) { got.emplace_back(t, m); });
  }
  const double lost = static_cast<double>(link.stats().lost) / link.stats().sent;
  EXPECT_NEAR(lost, 0.05, 0.005);
  EXPECT_EQ(link.stats().delivered + link.stats().lost, link.stats().sent);
  // Every delivered message arrived within one period (delay <= 50 ms < 66.7 ms).
  for (const auto& [t, m] : got) EXPECT_NEAR(t, m * period, 1e-9);
}

TEST(LossyLink, SameSeedSameFate) {
  auto run = [](std::uint64_t seed) {
    LossyLink<int> link(0.3, 0.0, 0.2, seed);
    std::vector<int> order;
    for (int i = 0; i < 200; ++i) {
      link.Send(i * 0.05, i);
      link.Deliver(i * 0.05, [&](int m) { order.push_back(m); });
    }
    link.Deliver(1e9, [&](int m) { order.push_back(m); });
    return order;
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
  // Delays up to 0.2 s over a 0.05 s period reorder some messages.
  const std::vector<int> order = run(7);
  bool reordered = false;
  for (std::size_t i = 1; i < order.size(); ++i) reordered |= order[i] < order[i - 1];
  EXPECT_TRUE(reordered);
}

TEST(LossyLink, PerfectLinkDeliversEverythingAtOnce) {
  LossyLink<int> link(0.0, 0.0, 0.0, 1);
  int n = 0;
  for (int i = 0; i < 10; ++i) {
    link.Send(i, i);
    link.Deliver(i, [&](int m) {
      EXPECT_EQ(m, i);
      ++n;
    });
  }
  EXPECT_EQ(n, 10);
}

}  // namespace
}  // namespace mdock::sim
