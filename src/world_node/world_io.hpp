// What the two simulated worlds on DDS share (world_node.cpp, one child; team_world_node.cpp,
// a team): the latest of a robot's messages with its age, a new docking id, the camera
// frame as a sensor_msgs/Image lent to DDS, the robots' task reports, and the run of a node
// with its DDS errors caught.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "mdock/transport/codec.hpp"
#include "mdock/transport/dds.hpp"
#include "mdock/transport/dds_types.hpp"
#include "mdock/transport/team_codec.hpp"
#include "mdock/transport/topics.hpp"
#include "mdock/world_node/world_node.hpp"

namespace mdock::world_node::io {

// The latest of one robot's messages and when it arrived (steady clock).
template <class T>
struct Latest {
  std::optional<T> value;
  double received_s = -1e9;
  // The value if it is younger than timeout_s, else none (its sender went silent).
  std::optional<T> Fresh(double now_s, double timeout_s) const {
    return value && now_s - received_s <= timeout_s ? value : std::nullopt;
  }
};

using transport::NewDockingId;

// The mission the mother announces on mother/mission/active each step while it is under
// way (a goal's, or the one a world gave her). A world adopts a mission once; one that
// starts its own forgets first what is under way already (another client's).
class ActiveMission {
 public:
  ActiveMission(const transport::Participant& p, const std::string& ns)
      : reader_(transport::MakeReader(p, transport::topics::kActiveMission, ns)) {}

  // Marks every mission announced so far as known (before asking for one of its own).
  void ForgetAnnounced(std::uint64_t* bad_messages) {
    while (auto m = Take(bad_messages)) known_id_ = m->docking_id;
  }
  // A mission not known before (then known), or none yet. want_id: only that one (0: any).
  std::optional<transport::MissionMessage> TakeNew(std::uint32_t want_id,
                                                   std::uint64_t* bad_messages) {
    while (auto m = Take(bad_messages)) {
      if (m->docking_id == 0 || m->docking_id == known_id_) continue;
      if (want_id != 0 && m->docking_id != want_id) continue;
      known_id_ = m->docking_id;
      return m;
    }
    return std::nullopt;
  }

 private:
  std::optional<transport::MissionMessage> Take(std::uint64_t* bad_messages) {
    while (reader_.Take(sample_.get())) {
      transport::MissionMessage m;
      if (transport::MissionFromWire(*sample_, &m)) return m;
      ++*bad_messages;
    }
    return std::nullopt;
  }

  transport::Reader<transport::wire::StationMission> reader_;
  transport::Sample<transport::wire::StationMission> sample_;
  std::uint32_t known_id_ = 0;
};

// The frame as bgr8 in child_camera, its pixels lent, not copied (DDS serialises them
// during the write): bgr must outlive the write.
inline transport::wire::Image ImageMessage(const cv::Mat& bgr, double stamp_s) {
  static char bgr8[] = "bgr8";
  static char camera_frame[] = "child_camera";
  transport::wire::Image image{};
  image.header.stamp = transport::TimeFromSeconds(stamp_s);
  image.header.frame_id = camera_frame;
  image.height = static_cast<uint32_t>(bgr.rows);
  image.width = static_cast<uint32_t>(bgr.cols);
  image.encoding = bgr8;
  image.step = static_cast<uint32_t>(bgr.step[0]);
  image.data._buffer = bgr.data;
  image.data._length = image.data._maximum = static_cast<uint32_t>(bgr.step[0] * bgr.rows);
  image.data._release = false;
  return image;
}

// Takes a robot's task reports into slot; one not of that robot, or not readable, counts
// in bad_messages.
inline void TakeTaskReports(const transport::Reader<transport::wire::TaskState>& reader,
                            transport::Robot robot, double now_s,
                            Latest<transport::TaskReport>& slot, std::uint64_t& bad_messages) {
  transport::Sample<transport::wire::TaskState> sample;
  while (reader.Take(sample.get())) {
    transport::TaskReport report;
    if (transport::TaskReportFromWire(*sample, &report) && report.robot == robot) {
      slot = {report, now_s};
    } else {
      ++bad_messages;
    }
  }
}

// Builds and runs a world node (Node(args..., result).Run() gives the end), the DDS
// configuration on loopback unless the user gave one; a DDS error ends it, in one line.
template <class Node, class Result, class... Args>
Result RunNode(const std::string& log_name, Args&&... args) {
  Result result;
  transport::UseLoopbackUnlessConfigured();
  try {
    Node node(std::forward<Args>(args)..., result);
    result.end = node.Run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", log_name.c_str(), e.what());
    result.end = WorldNodeEnd::kDdsError;
  }
  return result;
}

}  // namespace mdock::world_node::io
