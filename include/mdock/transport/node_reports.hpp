// The robots' processes' counts on exit, as the one JSON object `--json` prints.
#pragma once

#include <nlohmann/json.hpp>

#include "mdock/transport/child_node.hpp"
#include "mdock/transport/mother_node.hpp"

namespace mdock::transport {

// robot, state, failure, frames, frames_found, frames_rejected, frames_late, features_sent,
// detect_ms_median, features_writer.
nlohmann::json ChildReportJson(const ChildNodeReport& r);
// robot, state, messages_taken, accepted, rejected, malformed, take_errors, latency_ms
// {count, median, p99, max, over_0_5, over_1, over_2, over_5}.
nlohmann::json MotherReportJson(const MotherNodeReport& r);

}  // namespace mdock::transport
