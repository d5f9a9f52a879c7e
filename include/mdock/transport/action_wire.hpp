// The result and the feedback of mdock's actions between mission_report.hpp's structs and
// the generated C types: the four actions' Result_ and Feedback_ have the same members, so
// one template serves them all. Filling points the C struct into the C++ one (no copy, no
// DDS allocation): the C++ struct must outlive the write.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mdock/transport/mission_report.hpp"
#include "mdock_msgs/msg/ChildProgress.h"
#include "mdock_msgs/msg/ChildResult.h"

namespace mdock::transport {

namespace detail {
inline char* Chars(const std::string& s) { return const_cast<char*>(s.c_str()); }
inline std::string Str(const char* s) { return s ? s : ""; }
}  // namespace detail

// Points a Retrieve or Deploy goal's child_ids at ids (which must outlive the write).
template <class Goal>
void PointChildIds(std::vector<std::uint8_t>& ids, Goal* goal) {
  goal->child_ids._buffer = ids.data();
  goal->child_ids._length = goal->child_ids._maximum = static_cast<std::uint32_t>(ids.size());
  goal->child_ids._release = false;
}

// The wire children of a result or feedback while it is written.
struct WireChildren {
  std::vector<mdock_msgs_msg_dds__ChildResult_> results;
  std::vector<mdock_msgs_msg_dds__ChildProgress_> progress;
};

template <class Result>
void FillWireResult(const MissionResult& in, WireChildren& store, Result* out) {
  store.results.clear();
  for (const ChildOutcome& c : in.children) {
    mdock_msgs_msg_dds__ChildResult_ w{};
    w.child_id = static_cast<std::uint8_t>(c.child_id);
    w.success = c.success;
    w.error_code = static_cast<std::uint16_t>(c.code);
    w.error_msg = detail::Chars(c.error_msg);
    w.job = detail::Chars(c.job);
    w.capsule = static_cast<std::int8_t>(c.capsule);
    w.time_s = c.time_s;
    w.retries = static_cast<std::uint16_t>(c.retries);
    w.final_dxe_m = c.final_dxe_m;
    w.final_dalpha_rad = c.final_dalpha_rad;
    store.results.push_back(w);
  }
  out->error_code = static_cast<std::uint16_t>(in.code);
  out->error_msg = detail::Chars(in.message);
  out->children._buffer = store.results.data();
  out->children._length = out->children._maximum = static_cast<std::uint32_t>(store.results.size());
  out->children._release = false;
  out->time_s = in.time_s;
  out->mission_id = in.mission_id;
}

template <class Result>
MissionResult MissionResultFromWire(const Result& w) {
  MissionResult r;
  r.code = static_cast<MissionError>(w.error_code);
  r.message = detail::Str(w.error_msg);
  r.time_s = w.time_s;
  r.mission_id = w.mission_id;
  for (std::uint32_t k = 0; k < w.children._length; ++k) {
    const mdock_msgs_msg_dds__ChildResult_& c = w.children._buffer[k];
    ChildOutcome o;
    o.child_id = c.child_id;
    o.success = c.success;
    o.code = static_cast<MissionError>(c.error_code);
    o.error_msg = detail::Str(c.error_msg);
    o.job = detail::Str(c.job);
    o.capsule = c.capsule;
    o.time_s = c.time_s;
    o.retries = c.retries;
    o.final_dxe_m = c.final_dxe_m;
    o.final_dalpha_rad = c.final_dalpha_rad;
    r.children.push_back(o);
  }
  return r;
}

template <class Feedback>
void FillWireFeedback(const MissionFeedback& in, WireChildren& store, Feedback* out) {
  store.progress.clear();
  for (const ChildProgress& c : in.children) {
    mdock_msgs_msg_dds__ChildProgress_ w{};
    w.child_id = static_cast<std::uint8_t>(c.child_id);
    w.job = detail::Chars(c.job);
    w.task_state = detail::Chars(c.task_state);
    w.queue_position = static_cast<std::int8_t>(c.queue_position);
    w.capsule = static_cast<std::int8_t>(c.capsule);
    w.elapsed_s = c.elapsed_s;
    w.retries = static_cast<std::uint16_t>(c.retries);
    w.features_age_s = c.features_age_s;
    store.progress.push_back(w);
  }
  out->station_state = detail::Chars(in.station_state);
  out->elapsed_s = in.elapsed_s;
  out->mission_id = in.mission_id;
  out->children._buffer = store.progress.data();
  out->children._length = out->children._maximum =
      static_cast<std::uint32_t>(store.progress.size());
  out->children._release = false;
}

template <class Feedback>
MissionFeedback MissionFeedbackFromWire(const Feedback& w) {
  MissionFeedback f;
  f.station_state = detail::Str(w.station_state);
  f.elapsed_s = w.elapsed_s;
  f.mission_id = w.mission_id;
  for (std::uint32_t k = 0; k < w.children._length; ++k) {
    const mdock_msgs_msg_dds__ChildProgress_& c = w.children._buffer[k];
    ChildProgress p;
    p.child_id = c.child_id;
    p.job = detail::Str(c.job);
    p.task_state = detail::Str(c.task_state);
    p.queue_position = c.queue_position;
    p.capsule = c.capsule;
    p.elapsed_s = c.elapsed_s;
    p.retries = c.retries;
    p.features_age_s = c.features_age_s;
    f.children.push_back(p);
  }
  return f;
}

}  // namespace mdock::transport
