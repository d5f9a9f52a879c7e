// A run's files: states.csv's codes along the success path, and summary.json naming the kh
// that features.csv holds.
#include "mdock/sim/run_outputs.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mdock/sim/run_recorder.hpp"
#include "mdock/util/angles.hpp"

namespace mdock::sim {
namespace {

namespace fs = std::filesystem;
using control::ChildState;
using control::MotherState;

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RunOutputsTest, StateCodesAreFig14sThenTheSuccessPath) {
  for (const ChildState s : {ChildState::kLinking, ChildState::kApproaching, ChildState::kMatching,
                             ChildState::kDirected}) {
    EXPECT_EQ(ChildStateCode(s), control::PaperCState(s)) << control::ToString(s);
  }
  EXPECT_EQ(ChildStateCode(ChildState::kDocked), 5);
  EXPECT_EQ(ChildStateCode(ChildState::kUndocking), 6);
  EXPECT_EQ(ChildStateCode(ChildState::kUndocked), 7);
  for (const ChildState s :
       {ChildState::kBackingOff, ChildState::kRepositioning, ChildState::kClearing,
        ChildState::kWaiting, ChildState::kParking, ChildState::kFailed}) {
    EXPECT_EQ(ChildStateCode(s), 0) << control::ToString(s);
  }
  for (const MotherState s :
       {MotherState::kLinking, MotherState::kAligning, MotherState::kDirecting}) {
    EXPECT_EQ(MotherStateCode(s), control::PaperMState(s)) << control::ToString(s);
  }
  EXPECT_EQ(MotherStateCode(MotherState::kLifting), 4);
  EXPECT_EQ(MotherStateCode(MotherState::kHolding), 5);
  EXPECT_EQ(MotherStateCode(MotherState::kLowering), 6);
  EXPECT_EQ(MotherStateCode(MotherState::kIdle), 7);
  EXPECT_EQ(MotherStateCode(MotherState::kFailed), 0);
}

class RunOutputsFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mdock_run_outputs_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  const WorldConfig config_ = LoadWorldConfig(MDOCK_SOURCE_DIR "/config/world.yaml");
};

TEST_F(RunOutputsFilesTest, StatesCsvHasBothScalesAndADockingEndsHigh) {
  RunRecord record;
  record.states = {{0.0, ChildState::kLinking, MotherState::kLinking},
                   {1.0, ChildState::kDirected, MotherState::kLifting},
                   {2.0, ChildState::kDocked, MotherState::kHolding},
                   {3.0, ChildState::kFailed, MotherState::kFailed}};
  WriteRunOutputs(dir_.string(), config_, RunOptions{}, RunSummary{}, record);
  EXPECT_EQ(ReadAll(dir_ / "states.csv"),
            "t_s,child_state,mother_state,c_state,m_state,c_code,m_code\n"
            "0.0000,linking,linking,1,1,1,1\n"
            "1.0000,directed,lifting,4,0,4,4\n"
            "2.0000,docked,holding,0,0,5,5\n"
            "3.0000,failed,failed,0,0,0,0\n");
}

TEST_F(RunOutputsFilesTest, SummaryNamesWhichKhFeaturesCsvHolds) {
  RunRecord record;
  RunRecorder recorder(config_, record);
  const geometry::BenchmarkPose truth{0.0, 1.0, util::kPi / 2.0};
  vision::Detection detection;
  control::Features measured;
  recorder.Features(0.0, 0, truth, detection, measured);
  WriteRunOutputs(dir_.string(), config_, RunOptions{}, RunSummary{}, record);
  auto summary = nlohmann::json::parse(ReadAll(dir_ / "summary.json"));
  EXPECT_EQ(summary["features_kh"], "raw");  // the detector's, as simulate records it

  recorder.Features(recorder.TruthRow(0.1, 1, truth), measured);  // a message's (mdock world)
  WriteRunOutputs(dir_.string(), config_, RunOptions{}, RunSummary{}, record);
  summary = nlohmann::json::parse(ReadAll(dir_ / "summary.json"));
  EXPECT_EQ(summary["features_kh"], "roll_corrected");
}

}  // namespace
}  // namespace mdock::sim
