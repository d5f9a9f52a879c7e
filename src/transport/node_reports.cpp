#include "mdock/transport/node_reports.hpp"

#include <algorithm>

#include "mdock/util/quantile.hpp"

namespace mdock::transport {

namespace {

std::size_t CountOver(const std::vector<double>& v, double limit) {
  return static_cast<std::size_t>(
      std::count_if(v.begin(), v.end(), [limit](double x) { return x > limit; }));
}

// Cyclone's writer counters, with its cumulative times ("time_rexmit", "time_throttle",
// nanoseconds on its monotonic clock) in seconds and named so: "time_rexmit_s".
nlohmann::json WriterStatisticsJson(const std::map<std::string, std::uint64_t>& stats) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, value] : stats) {
    if (name.rfind("time_", 0) == 0) {
      j[name + "_s"] = static_cast<double>(value) * 1e-9;
    } else {
      j[name] = value;
    }
  }
  return j;
}

}  // namespace

nlohmann::json ChildReportJson(const ChildNodeReport& r) {
  return {{"robot", "child"},
          {"child_id", r.child_id},
          {"state", control::ToString(r.state)},
          {"failure", control::ToString(r.failure)},
          {"frames", r.counts.steps},
          {"frames_found", r.counts.frames_found},
          {"frames_rejected", r.images_rejected + r.counts.frames_wrong_size},
          {"frames_late", r.counts.frames_late},
          {"features_sent", r.counts.features_sent},
          {"detect_ms_median", r.detect_ms_median},
          {"features_writer", WriterStatisticsJson(r.features_writer)},
          {"bad_messages", r.bad_messages}};
}

nlohmann::json MotherReportJson(const MotherNodeReport& r) {
  const std::vector<double>& latency = r.latency_ms;
  nlohmann::json j = {
      {"robot", "mother"},
      {"state", control::ToString(r.state)},
      // messages_taken = superseded + pending + accepted + rejected + dropped_at_restart.
      {"messages_taken", r.messages_taken},
      {"superseded", r.superseded},
      {"pending", r.pending},
      {"accepted", r.accepted},
      {"rejected", r.rejected},
      {"dropped_at_restart", r.dropped_at_restart},
      {"malformed", r.malformed},
      {"take_errors", r.take_errors},
      {"latency_ms",
       {{"count", latency.size()},
        {"median", util::Quantile(latency, 0.5)},
        {"p99", util::Quantile(latency, 0.99)},
        {"max", latency.empty() ? 0.0 : *std::max_element(latency.begin(), latency.end())},
        {"over_0_5", CountOver(latency, 0.5)},
        {"over_1", CountOver(latency, 1.0)},
        {"over_2", CountOver(latency, 2.0)},
        {"over_5", CountOver(latency, 5.0)}}},
      {"bad_messages", r.bad_messages}};
  if (r.mission_id != 0) {
    j["team"] = {{"mission_id", r.mission_id},
                 {"station_state", control::ToString(r.station_state)},
                 // messages_taken = superseded + cleared + pending + stepped.
                 {"messages_taken", r.team_messages_taken},
                 {"superseded", r.team_superseded},
                 {"cleared", r.team_cleared},
                 {"pending", r.team_pending},
                 {"stepped", r.team_stepped}};
  }
  return j;
}

}  // namespace mdock::transport
