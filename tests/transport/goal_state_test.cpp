// An action goal's states and transitions as rcl_action's goal_state_machine.c, and the
// CancelGoal request's coverage (action_msgs/srv/CancelGoal).
#include "mdock/transport/goal_state.hpp"

#include <gtest/gtest.h>

namespace mdock::transport {
namespace {

TEST(GoalState, TransitionsAreTheDesignArticlesAndNothingElse) {
  using S = GoalStatus;
  using E = GoalEvent;
  const S all[] = {S::kUnknown,   S::kAccepted, S::kExecuting, S::kCanceling,
                   S::kSucceeded, S::kCanceled, S::kAborted};
  const E events[] = {E::kExecute, E::kCancelRequest, E::kSucceed, E::kAbort, E::kCanceled};
  int allowed = 0;
  for (S s : all) {
    for (E e : events) {
      if (NextGoalStatus(s, e)) ++allowed;
    }
  }
  EXPECT_EQ(allowed, 8);  // the table in goal_state.hpp
  EXPECT_EQ(NextGoalStatus(S::kAccepted, E::kExecute), S::kExecuting);
  EXPECT_EQ(NextGoalStatus(S::kAccepted, E::kCancelRequest), S::kCanceling);
  EXPECT_EQ(NextGoalStatus(S::kExecuting, E::kCancelRequest), S::kCanceling);
  EXPECT_EQ(NextGoalStatus(S::kExecuting, E::kSucceed), S::kSucceeded);
  EXPECT_EQ(NextGoalStatus(S::kExecuting, E::kAbort), S::kAborted);
  EXPECT_EQ(NextGoalStatus(S::kCanceling, E::kCanceled), S::kCanceled);
  EXPECT_EQ(NextGoalStatus(S::kCanceling, E::kSucceed), S::kSucceeded);
  EXPECT_EQ(NextGoalStatus(S::kCanceling, E::kAbort), S::kAborted);
  EXPECT_FALSE(NextGoalStatus(S::kAccepted, E::kSucceed));  // no shortcut past executing
  EXPECT_FALSE(NextGoalStatus(S::kExecuting, E::kCanceled));
  for (S s : {S::kSucceeded, S::kCanceled, S::kAborted}) {
    EXPECT_TRUE(IsTerminal(s));
    EXPECT_FALSE(IsActive(s));
  }
  EXPECT_EQ(static_cast<int>(S::kAborted), 6);  // action_msgs/GoalStatus's numbers
  EXPECT_STREQ(ToString(S::kCanceling), "canceling");
}

TEST(GoalState, CancelRequestCoversAsCancelGoalSrvSays) {
  GoalId a{}, b{}, zero{};
  a[0] = 1;
  b[0] = 2;
  const std::int64_t t1 = StampNs(10, 0), t2 = StampNs(20, 5);
  EXPECT_TRUE(CancelRequestCovers(zero, 0, a, t1));    // everything
  EXPECT_TRUE(CancelRequestCovers(a, 0, a, t2));       // that goal
  EXPECT_FALSE(CancelRequestCovers(a, 0, b, t1));      // not another
  EXPECT_TRUE(CancelRequestCovers(zero, t1, b, t1));   // at or before the stamp
  EXPECT_FALSE(CancelRequestCovers(zero, t1, b, t2));  // after it
  EXPECT_TRUE(CancelRequestCovers(a, t1, b, t1));      // the goal and those before
  EXPECT_TRUE(CancelRequestCovers(a, t1, a, t2));
  EXPECT_FALSE(CancelRequestCovers(a, t1, b, t2));
  EXPECT_EQ(StampNs(1, 500), 1000000500);
  EXPECT_EQ(ToString(a).size(), 32u);
}

}  // namespace
}  // namespace mdock::transport
