// mdock's four actions as types on the wire (idl/mdock_msgs/action, ros2/mdock_msgs/action):
// for each, a traits struct naming its generated C types, and its ROS name. The goal
// differs between them; the result and the feedback have one shape (mission_report.hpp),
// filled and read by action_wire.hpp.
#pragma once

#include <string>
#include <vector>

#include "action_msgs/msg/GoalStatusArray.h"
#include "action_msgs/srv/CancelGoal.h"
#include "mdock/transport/dds.hpp"
#include "mdock_msgs/action/Deploy.h"
#include "mdock_msgs/action/Dock.h"
#include "mdock_msgs/action/Retrieve.h"
#include "mdock_msgs/action/Undock.h"

namespace mdock::transport {

MDOCK_DDS_TYPE(action_msgs_msg_dds__GoalStatusArray_);
MDOCK_DDS_TYPE(action_msgs_srv_dds__CancelGoal_Request_);
MDOCK_DDS_TYPE(action_msgs_srv_dds__CancelGoal_Response_);

#define MDOCK_ACTION_TYPES(Name, ros_name)                                         \
  MDOCK_DDS_TYPE(mdock_msgs_action_dds__##Name##_SendGoal_Request_);               \
  MDOCK_DDS_TYPE(mdock_msgs_action_dds__##Name##_SendGoal_Response_);              \
  MDOCK_DDS_TYPE(mdock_msgs_action_dds__##Name##_GetResult_Request_);              \
  MDOCK_DDS_TYPE(mdock_msgs_action_dds__##Name##_GetResult_Response_);             \
  MDOCK_DDS_TYPE(mdock_msgs_action_dds__##Name##_FeedbackMessage_);                \
  struct Name##Action {                                                            \
    using Goal = mdock_msgs_action_dds__##Name##_Goal_;                            \
    using Result = mdock_msgs_action_dds__##Name##_Result_;                        \
    using Feedback = mdock_msgs_action_dds__##Name##_Feedback_;                    \
    using SendGoalRequest = mdock_msgs_action_dds__##Name##_SendGoal_Request_;     \
    using SendGoalResponse = mdock_msgs_action_dds__##Name##_SendGoal_Response_;   \
    using GetResultRequest = mdock_msgs_action_dds__##Name##_GetResult_Request_;   \
    using GetResultResponse = mdock_msgs_action_dds__##Name##_GetResult_Response_; \
    using FeedbackMessage = mdock_msgs_action_dds__##Name##_FeedbackMessage_;      \
    static constexpr const char* kRosName = ros_name;                              \
    static constexpr const char* kType = "mdock_msgs/action/" #Name;               \
  }

MDOCK_ACTION_TYPES(Retrieve, "mother/retrieve");
MDOCK_ACTION_TYPES(Deploy, "mother/deploy");
MDOCK_ACTION_TYPES(Dock, "mother/dock");
MDOCK_ACTION_TYPES(Undock, "mother/undock");
#undef MDOCK_ACTION_TYPES

namespace wire {
using GoalStatusArray = action_msgs_msg_dds__GoalStatusArray_;
using GoalStatusMsg = action_msgs_msg_dds__GoalStatus_;
using GoalInfo = action_msgs_msg_dds__GoalInfo_;
using CancelRequest = action_msgs_srv_dds__CancelGoal_Request_;
using CancelResponse = action_msgs_srv_dds__CancelGoal_Response_;
using Pose2D = geometry_msgs_msg_dds__Pose2D_;
}  // namespace wire

// The names of an action's five endpoints on the wire (rcl_action names.c; rmw_cyclonedds
// prefixes rq/ and rr/ and suffixes Request and Reply on a service's two topics).
struct ActionTopicNames {
  std::string send_goal_request, send_goal_reply;
  std::string cancel_request, cancel_reply;
  std::string get_result_request, get_result_reply;
  std::string feedback, status;
};
// ros_action: e.g. "mother/retrieve" (a namespace already applied).
ActionTopicNames ActionTopics(const std::string& ros_action);

// The mother's actions, for listings (`mdock topics`, the README).
struct ActionEndpointInfo {
  const char* action;  // "mother/retrieve"
  const char* type;    // "mdock_msgs/action/Retrieve"
  // Its send_goal, get_result and feedback types (cancel and status are action_msgs's).
  const dds_topic_descriptor_t* send_goal_request;
  const dds_topic_descriptor_t* send_goal_response;
  const dds_topic_descriptor_t* get_result_request;
  const dds_topic_descriptor_t* get_result_response;
  const dds_topic_descriptor_t* feedback;
};
const ActionEndpointInfo* AllActions(int* count);

// One of an action's eight topics on the wire: the three services' request and reply
// topics, feedback and status.
struct ActionEndpoint {
  std::string topic;  // e.g. "rq/mother/retrieve/_action/send_goalRequest"
  const dds_topic_descriptor_t* type;
  QosProfile qos;
  const char* from;
  const char* to;
};
std::vector<ActionEndpoint> ActionEndpoints(const ActionEndpointInfo& action,
                                            const std::string& ns);

}  // namespace mdock::transport
