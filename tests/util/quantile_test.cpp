// util::Quantile: nearest rank, the caller's sample untouched.
#include "mdock/util/quantile.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace mdock::util {
namespace {

TEST(Quantile, NearestRank) {
  const std::vector<double> v{5, 1, 4, 2, 3};
  EXPECT_EQ(Quantile(v, 0.0), 1);
  EXPECT_EQ(Quantile(v, 0.2), 1);   // rank ceil(1.0) = 1
  EXPECT_EQ(Quantile(v, 0.5), 3);   // rank ceil(2.5) = 3
  EXPECT_EQ(Quantile(v, 0.99), 5);  // rank ceil(4.95) = 5
  EXPECT_EQ(Quantile(v, 1.0), 5);
  EXPECT_EQ(v, (std::vector<double>{5, 1, 4, 2, 3}));
}

TEST(Quantile, P99OfAHundredIsTheSecondLargest) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i);
  EXPECT_EQ(Quantile(v, 0.99), 99);
  EXPECT_EQ(Quantile(v, 0.5), 50);  // the lower median of an even count
}

TEST(Quantile, EmptyIsZeroAndQIsClamped) {
  EXPECT_EQ(Quantile({}, 0.5), 0.0);
  EXPECT_EQ(Quantile({7, 8}, -1.0), 7);
  EXPECT_EQ(Quantile({7, 8}, 2.0), 8);
}

}  // namespace
}  // namespace mdock::util
