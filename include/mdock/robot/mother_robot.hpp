// The mother robot: everything her own computer runs, as one step function: her task
// machine of section 3.3 with its control law, and the features-freshness rule. No I/O, no
// clock of her own (time comes in), nothing allocated per step; the simulator, the DDS
// process and a board call the same Step.
//
// Freshness: her machine turns to align only by features younger than feature_timeout_s
// by their capture stamp; and once the child has spoken, she does not turn at all when no
// message has arrived for feature_timeout_s on her own monotonic clock (the link or the
// child is dead; a child whose clock runs ahead cannot keep her turning).
//
// Her docking begins when it is requested (the simulator's world starts both robots at
// once) or, without a request, with the child's first features message; until then she
// stands still and her timeouts do not run. A new docking id on the platform starts her
// afresh.
#pragma once

#include <cstdint>

#include "mdock/control/calibration.hpp"
#include "mdock/control/mother_task.hpp"
#include "mdock/robot/messages.hpp"
#include "mdock/robot/robot_config.hpp"

namespace mdock::robot {

struct MotherInputs {
  // The last features message to arrive since the previous step (the machine itself
  // refuses a duplicate or late one by its sequence number).
  bool message_arrived = false;
  control::FeatureMessage message;
  double message_arrival_steady_s = 0.0;  // when it arrived, on her monotonic clock
  double stamp_clock_s = 0.0;             // now, on the clock of the capture stamps (to age them)
  double steady_s = 0.0;                  // now, on her monotonic clock
  double dt_s = 0.0;                      // since her last step
  PlatformReading platform;
  RangeScan proximity;             // her ring, from her centre; beams 0: none fitted
  bool docking_requested = false;  // begin now, without waiting for the child's first message
};

struct MotherOutputs {
  bool waiting = false;      // her docking has not begun: she stands still
  double omega_radps = 0.0;  // her turn, after the freshness rule
  control::PlatformCommand platform = control::PlatformCommand::kHold;
  bool stale = false;          // the machine would turn, but the link has been silent
  bool sweep_blocked = false;  // her ring sees a robot inside her sweep: she does not turn
  double message_age_s = 0.0;  // of the last message to arrive, by its capture stamp
  bool transitioned = false;
  control::MotherTransition transition;
  bool restarted = false;  // a new docking id: started afresh
  control::MotherState restarted_from = control::MotherState::kLinking;
  std::uint32_t restarted_after_steps = 0;
  control::MotherStatus status;  // for the children
};

// What became of the features messages handed to Step (message_arrived), over her whole
// life (her machine's own counts start afresh with each docking): each is exactly one of
// accepted, rejected or dropped_at_restart, so arrived == accepted + rejected +
// dropped_at_restart.
struct MotherMessageCounts {
  std::uint64_t arrived = 0;
  std::uint64_t accepted = 0;  // acted on by her machine
  std::uint64_t rejected = 0;  // refused by her machine: a duplicate or late sequence number
  // Arrived in the step a new docking id restarted her: it may be the last docking's.
  std::uint64_t dropped_at_restart = 0;
};

class MotherRobot {
 public:
  // Throws std::invalid_argument naming every bad parameter.
  MotherRobot(const RobotConfig& config, const control::Calibration& calibration,
              control::DockingMode mode);

  MotherOutputs Step(const MotherInputs& in);

  const control::MotherTaskParams& params() const { return params_; }
  const control::MotherTaskState& task() const { return task_; }
  const MotherMessageCounts& message_counts() const { return message_counts_; }
  control::DockingMode mode() const { return params_.mode; }
  bool begun() const { return begun_; }
  std::uint32_t steps() const { return steps_; }
  std::uint32_t docking_id() const { return docking_id_; }
  const char* last_cause() const { return last_cause_; }
  // The child she serves now (granted), 0 none; her status names it. The team's station
  // layer sets it.
  void set_served_child(std::uint32_t id) { served_child_id_ = id; }
  double sweep_limit_m() const { return sweep_limit_m_; }

 private:
  bool SweepOccupied(const RangeScan& ring) const;
  control::MotherStatus Status(double stamp_s, bool sweep_blocked);

  control::MotherTaskParams params_;
  double sweep_limit_m_;  // her ring's readings below this: a robot inside her sweep
  control::MotherTaskState task_;
  bool begun_ = false;
  bool heard_ = false;  // a message has arrived in this docking: the freshness rule is armed
  control::FeatureMessage latest_;
  double latest_arrival_steady_s_ = 0.0;
  std::uint32_t docking_id_ = 0;
  std::uint32_t steps_ = 0;
  const char* last_cause_ = "";
  std::uint32_t served_child_id_ = 0;
  std::uint32_t status_seq_ = 0;
  MotherMessageCounts message_counts_;
};

}  // namespace mdock::robot
