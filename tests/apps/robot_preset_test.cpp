// The robot-only build (`cmake --preset robot`): it builds mdock-child and mdock-mother
// without OpenCV, Boost, Eigen or the simulator, and its child, played a file of raw frames,
// sends on the wire exactly the features `mdock features` measures on the same frames.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "cli_runner.hpp"
#include "mdock/sim/calibration_run.hpp"
#include "mdock/sim/camera_pose.hpp"
#include "mdock/sim/camera_renderer.hpp"
#include "mdock/sim/world_config.hpp"
#include "mdock/synth/frame_formats.hpp"
#include "mdock/transport/codec.hpp"
#include "mdock/transport/dds.hpp"
#include "mdock/transport/topics.hpp"
#include "mdock/vision/image_view.hpp"
#include "process_runner.hpp"

namespace mdock::testing {
namespace {

namespace fs = std::filesystem;
namespace tp = transport;

const std::string kSource = MDOCK_SOURCE_DIR;

fs::path TempDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("mdock_robot_" + std::to_string(::getpid())) / name;
  fs::create_directories(dir);
  return dir;
}

std::string Shell(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return "";
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
  const int status = ::pclose(pipe);
  return (WIFEXITED(status) && WEXITSTATUS(status) == 0 ? "ok\n" : "FAILED\n") + out;
}

// The robot preset, built once for the tests below into the build tree.
const fs::path& RobotBuild() {
  static const fs::path dir = fs::path(MDOCK_BINARY_DIR) / "robot-preset";
  static const std::string log =
      Shell("cd " + kSource + " && cmake --preset robot -B " + dir.string() +
            " >/dev/null && cmake --build " + dir.string() + " -j 2");
  EXPECT_EQ(log.rfind("ok\n", 0), 0u) << log;
  return dir;
}

TEST(RobotPreset, BuildsTheRobotsWithoutOpenCvBoostEigenOrTheSimulator) {
  const fs::path dir = RobotBuild();
  for (const char* robot : {"mdock-child", "mdock-mother"}) {
    const fs::path exe = dir / "apps/robot" / robot;
    ASSERT_TRUE(fs::exists(exe)) << exe;
    const std::string ldd = Shell("ldd " + exe.string());
    EXPECT_EQ(ldd.rfind("ok\n", 0), 0u) << ldd;
    for (const char* lib : {"opencv", "boost", "eigen", "mdock_sim", "mdock_io"}) {
      EXPECT_EQ(ldd.find(lib), std::string::npos) << robot << " links " << lib << ":\n" << ldd;
    }
  }
  // Nor a header of them, anywhere in the build.
  const std::string deps = Shell("cd " + dir.string() + " && ninja -t deps");
  for (const char* header :
       {"opencv2/", "boost/", "eigen3/", "mdock/sim/", "mdock/io/", "mdock/synth/"}) {
    EXPECT_EQ(deps.find(header), std::string::npos) << "the robot build includes " << header;
  }
  EXPECT_FALSE(fs::exists(dir / "apps/mdock/mdock"));
}

// Frames the child has not seen: the examples (made by mdock synth), then the default
// world's camera rendered from a few poses with realistic light, after a few dark frames
// (so the test's reader has matched before the benchmark shows).
std::vector<cv::Mat> TestFrames() {
  std::vector<cv::Mat> frames(4, cv::Mat(480, 640, CV_8UC3, cv::Scalar(20, 20, 20)));
  std::vector<fs::path> examples;
  for (const auto& entry : fs::directory_iterator(kSource + "/data/examples")) {
    if (entry.path().extension() == ".jpg") examples.push_back(entry.path());
  }
  std::sort(examples.begin(), examples.end());
  for (const fs::path& p : examples) frames.push_back(cv::imread(p.string()));
  const sim::WorldConfig world = sim::WorldConfig::Defaults();
  sim::CameraRenderer renderer(world.world, world.system.intrinsics());
  sim::Photometry light;
  light.gain = 0.8;
  light.cast_r = 1.1;
  light.noise_sigma = 3.0;
  int k = 0;
  for (const auto& [distance_m, angle_deg] :
       std::vector<std::pair<double, double>>{{0.5, 0}, {0.8, 20}, {1.2, -30}, {0.35, 8}}) {
    cv::Mat image;
    const sim::Pose2 X_WK = sim::CalibrationPose(world, distance_m, angle_deg);
    renderer.Render(sim::ChildCameraPose(world.world.child, world.robot().tilt_rad, X_WK),
                    sim::Pose2{}, light, static_cast<std::uint64_t>(++k), image);
    frames.push_back(image.clone());
  }
  return frames;
}

void WriteRawFrames(const std::vector<cv::Mat>& frames, vision::PixelFormat format,
                    const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  for (const cv::Mat& bgr : frames) {
    std::vector<std::uint8_t> bytes;
    if (format == vision::PixelFormat::kYuyv)
      bytes = synth::ToYuyv(bgr);
    else if (format == vision::PixelFormat::kRgb565)
      bytes = synth::ToRgb565(bgr);
    else
      bytes.assign(bgr.data, bgr.data + bgr.total() * bgr.elemSize());
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  }
}

std::vector<nlohmann::json> JsonLines(const std::string& text) {
  std::vector<nlohmann::json> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.front() == '{') lines.push_back(nlohmann::json::parse(line));
  }
  return lines;
}

void ExpectWireMatchesFeatures(vision::PixelFormat format, const char* format_name, int domain) {
  const fs::path dir = TempDir(format_name);
  const std::vector<cv::Mat> frames = TestFrames();
  const std::string raw = (dir / "frames.raw").string();
  WriteRawFrames(frames, format, raw);
  // The default world, with its camera played at 10 frames a second.
  const std::string config = (dir / "world.yaml").string();
  std::ofstream(config) << "simulation:\n  camera_rate_hz: 10\n";
  const std::string calibration = kSource + "/config/calibration.yaml";

  tp::UseLoopbackUnlessConfigured();
  const tp::Participant participant(static_cast<dds_domainid_t>(domain));
  const auto features_in = tp::MakeReader(participant, tp::topics::kChildFeatures, "");
  const std::string exe = (RobotBuild() / "apps/robot/mdock-child").string();
  MdockProcess child(exe,
                     {"--config", config, "--calibration", calibration, "--frames", raw,
                      "--frame-format", format_name, "--input-timeout", "2", "--json"},
                     domain, (dir / "child").string());
  ASSERT_TRUE(child.started());
  std::map<std::uint32_t, control::FeatureMessage> wire;  // by seq: frame seq - 1
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (wire.size() < frames.size() && std::chrono::steady_clock::now() < give_up &&
         !child.Wait(0.0)) {
    features_in.Wait(DDS_MSECS(100));
    tp::Sample<tp::wire::ImageFeatures> m;
    while (features_in.Take(m.get())) {
      control::FeatureMessage message;
      ASSERT_TRUE(tp::FeatureMessageFromWire(*m, &message));
      wire[message.seq] = message;
    }
  }
  // The file's end, then a stop as a user would give it.
  for (int i = 0; i < 200 && child.err().find("no more frames") == std::string::npos; ++i)
    child.Wait(0.01);
  child.Signal(SIGINT);
  ASSERT_EQ(child.Wait(5.0), std::optional<int>(0)) << child.err();
  const std::vector<nlohmann::json> counts = JsonLines(child.out());
  ASSERT_EQ(counts.size(), 1u) << child.out();
  EXPECT_EQ(counts[0]["frames"], frames.size()) << "every frame acted on: " << counts[0].dump();
  EXPECT_EQ(counts[0]["frames_late"], 0);
  EXPECT_NE(child.err().find("no more frames"), std::string::npos) << child.err();

  const CliResult measured = RunMdock("features --config " + config + " --frames " + raw +
                                      " --frame-format " + format_name + " --track --json");
  ASSERT_EQ(measured.exit_code, 0) << measured.err;
  const std::vector<nlohmann::json> lines = JsonLines(measured.out);
  ASSERT_EQ(lines.size(), frames.size());
  int found = 0, compared = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto it = wire.find(static_cast<std::uint32_t>(i + 1));
    if (it == wire.end()) {
      EXPECT_LT(i, 4u) << "frame " << i << " (with the benchmark) never came over the wire";
      continue;
    }
    ++compared;
    const control::Features& f = it->second.features;
    ASSERT_EQ(f.found, lines[i]["found"].get<bool>()) << "frame " << i;
    if (!f.found) continue;
    ++found;
    EXPECT_EQ(f.uh_px, lines[i]["uh"].get<double>()) << "frame " << i;
    EXPECT_EQ(f.vh_px, lines[i]["vh"].get<double>()) << "frame " << i;
    EXPECT_EQ(f.su_px, lines[i]["su"].get<double>()) << "frame " << i;
    EXPECT_EQ(f.kh, lines[i]["kh_corrected"].get<double>()) << "frame " << i;
  }
  EXPECT_GE(compared, static_cast<int>(frames.size()) - 4);
  EXPECT_GE(found, 8) << "the benchmark in the examples and the rendered views";
}

TEST(RobotPreset, ChildFromRawYuyvFramesSendsWhatFeaturesMeasures) {
  ExpectWireMatchesFeatures(vision::PixelFormat::kYuyv, "yuyv", 96);
}

TEST(RobotPreset, ChildFromRawRgb565FramesSendsWhatFeaturesMeasures) {
  ExpectWireMatchesFeatures(vision::PixelFormat::kRgb565, "rgb565", 97);
}

TEST(RobotPreset, BadFramesFileIsOneLineAndExitTwo) {
  const fs::path dir = TempDir("bad");
  const std::string raw = (dir / "short.raw").string();
  std::ofstream(raw) << "not a whole frame";
  const std::string exe = (RobotBuild() / "apps/robot/mdock-child").string();
  MdockProcess child(exe, {"--calibration", kSource + "/config/calibration.yaml", "--frames", raw},
                     98, (dir / "child").string());
  EXPECT_EQ(child.Wait(10.0), std::optional<int>(2));
  const std::string err = child.err();
  EXPECT_NE(err.find("short.raw"), std::string::npos) << err;
  EXPECT_NE(err.find("not a whole number of 614400-byte frames"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  // A robot has no simulator to measure a calibration: without one it says so.
  MdockProcess bare(exe, {"--frames", raw}, 98, (dir / "bare").string());
  EXPECT_EQ(bare.Wait(10.0), std::optional<int>(2));
  EXPECT_NE(bare.err().find("no calibration"), std::string::npos) << bare.err();
  // A V4L2 device that is not there.
  MdockProcess camera(
      exe, {"--calibration", kSource + "/config/calibration.yaml", "--camera", "/dev/video-none"},
      98, (dir / "camera").string());
  EXPECT_EQ(camera.Wait(10.0), std::optional<int>(2));
  EXPECT_NE(camera.err().find("/dev/video-none: cannot open"), std::string::npos) << camera.err();
}

}  // namespace
}  // namespace mdock::testing
