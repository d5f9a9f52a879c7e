// A run's records (RunRecord) as both runners make them: `RunDocking` in one process and
// `mdock world` over DDS. Each features row sets the measurement beside the truth of the
// frame and what the paper's model predicts from it.
#pragma once

#include <cstdint>

#include "mdock/control/child_task.hpp"
#include "mdock/control/features.hpp"
#include "mdock/control/mother_task.hpp"
#include "mdock/geometry/benchmark_projection.hpp"
#include "mdock/geometry/camera.hpp"
#include "mdock/sim/docking_run.hpp"
#include "mdock/vision/detection.hpp"

namespace mdock::sim {

class DockingWorld;

class RunRecorder {
 public:
  // Appends to record, which must outlive the recorder.
  RunRecorder(const WorldConfig& config, RunRecord& record);

  // A frame's truth and the model's features from it; the measurement is not filled in.
  FeatureRow TruthRow(double t_s, std::uint32_t frame, const geometry::BenchmarkPose& truth) const;
  // The detector's result for the frame: its raw kh, NG and fit beside the kh acted on.
  void Features(double t_s, std::uint32_t frame, const geometry::BenchmarkPose& truth,
                const vision::Detection& detection, const control::Features& measured);
  // The features as the child sent them (roll-corrected kh; NG and the fit not sent: 0),
  // for a row from TruthRow.
  void Features(FeatureRow row, const control::Features& sent);

  void Transition(double t_s, const char* robot, const char* from, const char* to,
                  const char* cause);
  void Transition(double t_s, const char* robot, const control::Transition& t);
  void Transition(double t_s, const char* robot, const control::MotherTransition& t);

  // The step's trajectory and states rows.
  void Step(double t_s, const DockingWorld& world, const control::ChildCommand& child_command,
            double mother_omega_radps, bool platform_raised, control::ChildState child,
            control::MotherState mother);

 private:
  geometry::CameraIntrinsics intrinsics_;
  geometry::CameraMount mount_;
  double benchmark_width_m_;
  RunRecord& record_;
};

}  // namespace mdock::sim
