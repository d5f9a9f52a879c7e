// The action server answers each client on its own reply reader: a client whose reader is
// announced after its request arrives still gets its answer, while another client's reader
// is already matched (the race a loaded machine shows: DDS announces a participant's
// readers and writers apart).
#include "mdock/transport/action_server.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <thread>

#include "mdock/transport/action_client.hpp"
#include "mdock/transport/dds.hpp"

namespace mdock::transport {
namespace {

// A domain of its own, so the test neither sees nor disturbs a ROS 2 system nearby.
constexpr dds_domainid_t kTestDomain = 79;

// An action of each test's own: ctest runs the tests of this file side by side.
std::string TestAction() {
  return std::string("/action_server_test/") +
         ::testing::UnitTest::GetInstance()->current_test_info()->name();
}

// Polls until done() or timeout_s; true if done.
bool PollUntil(ActionServer<RetrieveAction>& server, const std::function<bool()>& done,
               double timeout_s) {
  const double until = util::SteadySeconds() + timeout_s;
  while (!done()) {
    if (util::SteadySeconds() > until) return false;
    server.Poll([](const GoalId&, const RetrieveAction::Goal&) { return true; },
                [](const GoalId&) { return true; });
    SleepSeconds(0.005);
  }
  return true;
}

TEST(DdsActionServer, UserDataValueFindsItsKeyAmongOthers) {
  EXPECT_EQ(UserDataValue("clientid=1.2.3;", "clientid"), "1.2.3");
  EXPECT_EQ(UserDataValue("typehash=RIHS01_ab;clientid=7.8;", "clientid"), "7.8");
  EXPECT_EQ(UserDataValue("serviceid=7.8;", "clientid"), "");
  EXPECT_EQ(UserDataValue("clientid", "clientid"), "");
  EXPECT_EQ(UserDataValue("clientid=9", "clientid"), "9");
  EXPECT_EQ(UserDataValue("", "clientid"), "");
}

// A client of the raw endpoints, whose reply readers are made only when asked.
struct LateClient {
  explicit LateClient(const Participant& p)
      : participant(p),
        names(ActionTopics(TestAction())),
        user_data("clientid=" + p.NextServiceClientId() + ";typehash=RIHS01_0;"),
        goal_out(p, names.send_goal_request, QosProfile::kReliable10, user_data, true),
        result_out(p, names.get_result_request, QosProfile::kReliable10, user_data, true) {}

  void SendGoal(std::uint8_t first_id_byte) {
    RetrieveAction::SendGoalRequest req{};
    req.rmw_client_guid = goal_out.InstanceHandle();
    req.rmw_sequence = 1;
    req.goal_id.uuid[0] = first_id_byte;
    char policy[] = "";
    req.goal.policy = policy;
    goal_out.Write(req);
  }
  void AskResultOfUnknownGoal() {
    RetrieveAction::GetResultRequest req{};
    req.rmw_client_guid = goal_out.InstanceHandle();
    req.rmw_sequence = 2;
    req.goal_id.uuid[0] = 0xEE;
    result_out.Write(req);
  }

  const Participant& participant;
  ActionTopicNames names;
  std::string user_data;
  Writer<RetrieveAction::SendGoalRequest> goal_out;
  Writer<RetrieveAction::GetResultRequest> result_out;
};

TEST(DdsActionServer, AReplyWaitsForItsOwnClientsReaderNotAnyReader) {
  UseLoopbackUnlessConfigured();
  const Participant server_p(kTestDomain), other_p(kTestDomain), late_p(kTestDomain);
  ActionServer<RetrieveAction> server(server_p, TestAction());
  // Another client first: the server's reply writers then have a matched reader.
  ActionClient<RetrieveAction> other(other_p, TestAction());
  ASSERT_TRUE(PollUntil(
      server, [&] { return other.ServerAvailable(); }, 10.0));

  LateClient late(late_p);
  ASSERT_TRUE(PollUntil(
      server,
      [&] { return late.goal_out.MatchedReaders() > 0 && late.result_out.MatchedReaders() > 0; },
      10.0));
  late.SendGoal(0x42);
  late.AskResultOfUnknownGoal();
  // Both requests are taken and answered, but the answers wait: the client has no reader.
  ASSERT_TRUE(PollUntil(
      server, [&] { return server.PendingReplies() == 2; }, 10.0));
  PollUntil(
      server, [] { return false; }, 0.3);
  EXPECT_EQ(server.PendingReplies(), 2u);

  // Its readers appear: the answers reach them, each with its request's header.
  Reader<RetrieveAction::SendGoalResponse> goal_in(late_p, late.names.send_goal_reply,
                                                   QosProfile::kReliable10, late.user_data, true);
  Reader<RetrieveAction::GetResultResponse> result_in(
      late_p, late.names.get_result_reply, QosProfile::kReliable10, late.user_data, true);
  Sample<RetrieveAction::SendGoalResponse> goal_reply;
  Sample<RetrieveAction::GetResultResponse> result_reply;
  bool got_goal = false, got_result = false;
  ASSERT_TRUE(PollUntil(
      server,
      [&] {
        got_goal = got_goal || goal_in.Take(goal_reply.get());
        got_result = got_result || result_in.Take(result_reply.get());
        return got_goal && got_result;
      },
      10.0))
      << "goal reply " << got_goal << ", result reply " << got_result;
  EXPECT_EQ(server.PendingReplies(), 0u);
  EXPECT_EQ(goal_reply->rmw_client_guid, late.goal_out.InstanceHandle());
  EXPECT_EQ(goal_reply->rmw_sequence, 1);
  EXPECT_TRUE(goal_reply->accepted);
  EXPECT_EQ(result_reply->rmw_sequence, 2);
  EXPECT_EQ(result_reply->status, static_cast<std::int8_t>(GoalStatus::kUnknown));
}

TEST(DdsActionServer, AReplyWhoseClientNeverShowsItsReaderIsDroppedInTime) {
  UseLoopbackUnlessConfigured();
  const Participant server_p(kTestDomain), late_p(kTestDomain);
  ActionServer<RetrieveAction> server(server_p, TestAction(), 900.0, /*reply_wait_s=*/0.5);
  LateClient late(late_p);
  ASSERT_TRUE(PollUntil(
      server, [&] { return late.goal_out.MatchedReaders() > 0; }, 10.0));
  const double sent_s = util::SteadySeconds();
  late.SendGoal(0x43);
  ASSERT_TRUE(PollUntil(
      server, [&] { return server.PendingReplies() == 1; }, 10.0));
  ASSERT_TRUE(PollUntil(
      server, [&] { return server.PendingReplies() == 0; }, 10.0));
  EXPECT_GE(util::SteadySeconds() - sent_s, 0.5);  // reply_wait_s
}

TEST(DdsActionServer, AStockClientIsAnsweredAtOnce) {
  UseLoopbackUnlessConfigured();
  const Participant server_p(kTestDomain), client_p(kTestDomain);
  ActionServer<RetrieveAction> server(server_p, TestAction());
  ActionClient<RetrieveAction> client(client_p, TestAction());
  ASSERT_TRUE(PollUntil(
      server, [&] { return client.ServerAvailable(); }, 10.0));
  // The server polls on a thread of its own while the client waits for the answer.
  std::atomic<bool> stop{false};
  std::thread loop([&] {
    PollUntil(
        server, [&] { return stop.load(); }, 20.0);
  });
  RetrieveAction::Goal goal{};
  char policy[] = "";
  goal.policy = policy;
  GoalId id{};
  id[0] = 0x44;
  const std::optional<bool> accepted = client.SendGoal(id, goal, 5.0);
  stop = true;
  loop.join();
  ASSERT_TRUE(accepted.has_value());
  EXPECT_TRUE(*accepted);
  EXPECT_EQ(server.PendingReplies(), 0u);
}

}  // namespace
}  // namespace mdock::transport
