#include "mdock/sim/run_recorder.hpp"

#include "mdock/sim/camera_pose.hpp"
#include "mdock/sim/docking_world.hpp"

namespace mdock::sim {

RunRecorder::RunRecorder(const WorldConfig& config, RunRecord& record)
    : intrinsics_(config.system.intrinsics()),
      mount_(config.robot().mount()),
      benchmark_width_m_(config.world.benchmark.width_m),
      record_(record) {}

FeatureRow RunRecorder::TruthRow(double t_s, std::uint32_t frame,
                                 const geometry::BenchmarkPose& truth) const {
  const geometry::PredictedFeatures model =
      geometry::PredictFeatures(intrinsics_, mount_, truth, benchmark_width_m_);
  FeatureRow row{};
  row.t_s = t_s;
  row.frame = frame;
  row.true_alpha_rad = truth.alpha_rad;
  row.true_xe_m = truth.xe_m;
  row.true_ye_m = truth.ye_m;
  row.model_in_view = model.in_view;
  row.model_uh_px = model.uh_px;
  row.model_vh_px = model.vh_px;
  row.model_kh = model.kh;
  row.model_su_px = model.su_px;
  return row;
}

void RunRecorder::Features(double t_s, std::uint32_t frame, const geometry::BenchmarkPose& truth,
                           const vision::Detection& detection, const control::Features& measured) {
  FeatureRow row = TruthRow(t_s, frame, truth);
  row.found = measured.found;
  row.uh_px = detection.uh_px;
  row.vh_px = detection.vh_px;
  row.kh = detection.kh;
  row.su_px = detection.su_px;
  row.ng = detection.ng;
  row.fit_rms_px = detection.fit_rms_px;
  row.kh_corrected = measured.kh;
  record_.features.push_back(row);
}

void RunRecorder::Features(FeatureRow row, const control::Features& sent) {
  row.found = sent.found;
  row.uh_px = sent.uh_px;
  row.vh_px = sent.vh_px;
  row.kh = sent.kh;
  row.kh_corrected = sent.kh;
  row.su_px = sent.su_px;
  record_.features.push_back(row);
  record_.features_kh_raw = false;
}

void RunRecorder::Transition(double t_s, const char* robot, const char* from, const char* to,
                             const char* cause) {
  record_.events.push_back({t_s, robot, from, to, cause});
}

void RunRecorder::Transition(double t_s, const char* robot, const control::Transition& t) {
  Transition(t_s, robot, control::ToString(t.from), control::ToString(t.to), t.cause);
}

void RunRecorder::Transition(double t_s, const char* robot, const control::MotherTransition& t) {
  Transition(t_s, robot, control::ToString(t.from), control::ToString(t.to), t.cause);
}

void RunRecorder::Step(double t_s, const DockingWorld& world,
                       const control::ChildCommand& child_command, double mother_omega_radps,
                       bool platform_raised, control::ChildState child,
                       control::MotherState mother) {
  record_.states.push_back({t_s, child, mother});
  TrajectoryRow row{};
  row.t_s = t_s;
  row.X_WK = world.X_WK();
  row.mother_yaw_rad = world.X_WM().yaw_rad;
  row.child_v_mps = child_command.v_mps;
  row.child_omega_radps = child_command.omega_radps;
  row.mother_omega_radps = mother_omega_radps;
  row.platform_raised = platform_raised;
  record_.trajectory.push_back(row);
}

}  // namespace mdock::sim
