#include "mdock/sim/video_recorder.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace mdock::sim {
namespace {

namespace fs = std::filesystem;

constexpr int kFrames = 20;
const cv::Size kCameraPx{640, 480};
const cv::Size kTopDownPx{240, 240};  // scaled up to the camera's height
constexpr int kCaptionPx = 24;

class VideoRecorderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("mdock_video_recorder_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A bluish camera frame with a moving white disc and a greenish top-down view.
  static cv::Mat Camera(int i) {
    cv::Mat m(kCameraPx, CV_8UC3, cv::Scalar(160, 60, 40));
    cv::circle(m, {40 + 25 * i, 240}, 30, cv::Scalar(255, 255, 255), cv::FILLED);
    return m;
  }
  static cv::Mat TopDown(int i) {
    cv::Mat m(kTopDownPx, CV_8UC3, cv::Scalar(50, 170, 60));
    cv::rectangle(m, cv::Rect(10 + 5 * i, 100, 20, 20), cv::Scalar(0, 0, 0), cv::FILLED);
    return m;
  }

  // Writes kFrames and reads them back, checking count, size and where each image went.
  void RoundTrip(const std::string& name, const std::string& expected_codec) {
    const std::string path = (dir_ / name).string();
    const cv::Size frame_px = SideBySideFrameSize(kCameraPx, kTopDownPx, kCaptionPx);
    ASSERT_EQ(frame_px, cv::Size(640 + 480, 480 + kCaptionPx));
    {
      VideoRecorder rec;
      ASSERT_TRUE(rec.Open(path, 10.0, frame_px, kCaptionPx)) << rec.error();
      EXPECT_EQ(rec.codec(), expected_codec);
      for (int i = 0; i < kFrames; ++i) {
        ASSERT_TRUE(rec.Write(Camera(i), TopDown(i), "t " + std::to_string(i) + " s"));
      }
      EXPECT_EQ(rec.frames_written(), kFrames);
      rec.Close();
      EXPECT_FALSE(rec.is_open());
    }
    cv::VideoCapture cap(path);
    ASSERT_TRUE(cap.isOpened()) << path;
    int frames = 0;
    cv::Mat frame;
    while (cap.read(frame)) {
      ASSERT_EQ(frame.size(), frame_px);
      // Lossy codecs: compare region means, away from the moving shapes.
      const cv::Scalar cam = cv::mean(frame(cv::Rect(20, 20, 200, 100)));
      const cv::Scalar top = cv::mean(frame(cv::Rect(700, 300, 300, 120)));
      const cv::Scalar strip = cv::mean(frame(cv::Rect(900, 480, 200, kCaptionPx)));
      EXPECT_NEAR(cam[0], 160, 12);
      EXPECT_NEAR(cam[2], 40, 12);
      EXPECT_NEAR(top[1], 170, 12);
      EXPECT_NEAR(top[2], 60, 12);
      EXPECT_NEAR(strip[1], 40, 12);
      ++frames;
    }
    EXPECT_EQ(frames, kFrames);
  }

  fs::path dir_;
};

TEST_F(VideoRecorderTest, WritesMp4) { RoundTrip("run.mp4", "avc1"); }

TEST_F(VideoRecorderTest, WritesAvi) { RoundTrip("run.avi", "MJPG"); }

TEST_F(VideoRecorderTest, ExtensionIsCaseInsensitive) { RoundTrip("RUN.MP4", "avc1"); }

TEST_F(VideoRecorderTest, RefusesUnknownExtension) {
  const std::string path = (dir_ / "run.mkv").string();
  VideoRecorder rec;
  EXPECT_FALSE(rec.Open(path, 10.0, {640, 480}));
  EXPECT_EQ(rec.error(), path + ": unsupported video extension '.mkv' (use .mp4 or .avi)");
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(rec.Open((dir_ / "run").string(), 10.0, {640, 480}));
  EXPECT_NE(rec.error().find("unsupported video extension ''"), std::string::npos);
}

TEST_F(VideoRecorderTest, RefusesMissingDirectory) {
  const std::string path = (dir_ / "no" / "such" / "run.mp4").string();
  VideoRecorder rec;
  EXPECT_FALSE(rec.Open(path, 10.0, {640, 480}));
  EXPECT_EQ(rec.error(),
            path + ": directory '" + (dir_ / "no" / "such").string() + "' does not exist");
  EXPECT_EQ(rec.error().find('\n'), std::string::npos);
  EXPECT_FALSE(rec.Write(Camera(0), TopDown(0)));
}

TEST_F(VideoRecorderTest, RefusesDirectoryThatIsAFile) {
  const fs::path file = dir_ / "plain_file";
  std::ofstream(file) << "x";
  const std::string path = (file / "run.avi").string();
  VideoRecorder rec;
  EXPECT_FALSE(rec.Open(path, 10.0, {640, 480}));
  EXPECT_EQ(rec.error(), path + ": '" + file.string() + "' is not a directory");
}

TEST_F(VideoRecorderTest, RefusesUnwritableDirectory) {
  if (::geteuid() == 0) GTEST_SKIP() << "root may write to any directory";
  const fs::path ro = dir_ / "read_only";
  fs::create_directories(ro);
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
  const std::string path = (ro / "run.mp4").string();
  VideoRecorder rec;
  EXPECT_FALSE(rec.Open(path, 10.0, {640, 480}));
  EXPECT_EQ(rec.error(), path + ": cannot create the file: Permission denied");
  fs::permissions(ro, fs::perms::owner_all);
}

TEST_F(VideoRecorderTest, RefusesBadSizeAndRate) {
  const std::string path = (dir_ / "run.mp4").string();
  VideoRecorder rec;
  EXPECT_FALSE(rec.Open(path, 10.0, {641, 480}));
  EXPECT_EQ(rec.error(), path + ": frame size 641x480 must have even sides");
  EXPECT_FALSE(rec.Open(path, 0.0, {640, 480}));
  EXPECT_EQ(rec.error(), path + ": frame rate must be in (0, 1000] fps");
  EXPECT_FALSE(rec.Open(path, 10.0, {0, 480}));
  EXPECT_NE(rec.error().find("frame size 0x480"), std::string::npos);
}

TEST(ComposeSideBySideTest, PlacesBothImagesAtTheSameHeight) {
  const cv::Mat camera(480, 640, CV_8UC3, cv::Scalar(10, 20, 30));
  const cv::Mat topdown(240, 240, CV_8UC3, cv::Scalar(200, 100, 0));
  const cv::Size size = SideBySideFrameSize(camera.size(), topdown.size());
  EXPECT_EQ(size, cv::Size(1120, 480));
  const cv::Mat frame = ComposeSideBySide(camera, topdown, size);
  ASSERT_EQ(frame.size(), size);
  EXPECT_EQ(frame.at<cv::Vec3b>(240, 639), cv::Vec3b(10, 20, 30));
  EXPECT_EQ(frame.at<cv::Vec3b>(240, 640), cv::Vec3b(200, 100, 0));
  EXPECT_EQ(frame.at<cv::Vec3b>(479, 1119), cv::Vec3b(200, 100, 0));

  // A frame too narrow for both at full height: both shrink alike and stay centred.
  const cv::Mat narrow = ComposeSideBySide(camera, topdown, {560, 480});
  EXPECT_EQ(narrow.at<cv::Vec3b>(240, 100), cv::Vec3b(10, 20, 30));
  EXPECT_EQ(narrow.at<cv::Vec3b>(240, 500), cv::Vec3b(200, 100, 0));
  EXPECT_EQ(narrow.at<cv::Vec3b>(10, 100), cv::Vec3b(0, 0, 0));  // letterbox

  // Grey images are accepted.
  const cv::Mat grey(480, 640, CV_8UC1, cv::Scalar(77));
  const cv::Mat mixed = ComposeSideBySide(grey, topdown, size);
  EXPECT_EQ(mixed.at<cv::Vec3b>(0, 0), cv::Vec3b(77, 77, 77));
}

}  // namespace
}  // namespace mdock::sim
