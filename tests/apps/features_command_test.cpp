#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <fstream>
#include <vector>

#include "cli_runner.hpp"

namespace mdock::testing {
namespace {

namespace fs = std::filesystem;

// A crisp benchmark with its crossing between columns 300|301 and rows 200|201, BGR.
cv::Mat CheckerFrame(int cu = 301, int cv_ = 201, int block = 40) {
  cv::Mat img(480, 640, CV_8UC3, cv::Scalar(120, 120, 120));
  const cv::Scalar red(40, 35, 200), green(60, 170, 40);
  cv::rectangle(img, cv::Rect(cu - block, cv_ - block, block, block), red, cv::FILLED);
  cv::rectangle(img, cv::Rect(cu, cv_ - block, block, block), green, cv::FILLED);
  cv::rectangle(img, cv::Rect(cu - block, cv_, block, block), green, cv::FILLED);
  cv::rectangle(img, cv::Rect(cu, cv_, block, block), red, cv::FILLED);
  return img;
}

std::vector<std::uint8_t> Bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::vector<std::uint8_t>((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
}
void Write(const fs::path& p, const std::vector<std::uint8_t>& b, std::size_t n) {
  std::ofstream(p, std::ios::binary)
      .write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(n));
}

class FeaturesCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mdock_features_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ASSERT_TRUE(cv::imwrite((dir_ / "good.png").string(), CheckerFrame()));
    ASSERT_TRUE(
        cv::imwrite((dir_ / "good.jpg").string(), CheckerFrame(), {cv::IMWRITE_JPEG_QUALITY, 95}));
    ASSERT_TRUE(cv::imwrite((dir_ / "good.bmp").string(), CheckerFrame()));
    ASSERT_TRUE(cv::imwrite((dir_ / "good.ppm").string(), CheckerFrame()));
    ASSERT_TRUE(cv::imwrite((dir_ / "empty_scene.png").string(),
                            cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 90, 90))));
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string P(const char* name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(FeaturesCommand, JsonLinesHaveTheKeysAndTheExactFeatures) {
  const CliResult r =
      RunMdock("features --json " + P("good.png") + " " + P("good.bmp") + " " + P("good.ppm"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(CountLines(r.out), 3) << r.out;
  std::istringstream lines(r.out);
  std::string line;
  while (std::getline(lines, line)) {
    const auto j = nlohmann::json::parse(line);
    for (const char* k : {"file", "frame", "found", "uh", "vh", "kh", "su", "ng"})
      EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_TRUE(j["found"].get<bool>());
    EXPECT_DOUBLE_EQ(j["uh"].get<double>(), 300.5);
    EXPECT_DOUBLE_EQ(j["vh"].get<double>(), 200.5);
    EXPECT_DOUBLE_EQ(j["kh"].get<double>(), 0.0);
    EXPECT_EQ(j["su"].get<int>(), 80);
    EXPECT_EQ(j["ng"].get<int>(), 256);
    EXPECT_EQ(j["frame"].get<int>(), 0);
  }
}

TEST_F(FeaturesCommand, JpegIsFoundNearTheCrossing) {
  const CliResult r = RunMdock("features --json " + P("good.jpg"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["found"].get<bool>());
  EXPECT_NEAR(j["uh"].get<double>(), 300.5, 0.5);
}

TEST_F(FeaturesCommand, NotFoundIsNormal) {
  const CliResult r = RunMdock("features --json " + P("empty_scene.png"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["found"].get<bool>());
  EXPECT_TRUE(j["uh"].is_null());
}

TEST_F(FeaturesCommand, DirectoryIsExpandedInNameOrder) {
  const CliResult r = RunMdock("features --json " + dir_.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(CountLines(r.out), 5);
  EXPECT_LT(r.out.find("empty_scene.png"), r.out.find("good.bmp"));
}

TEST_F(FeaturesCommand, EachBadInputIsOneLineAndTheOthersStillRun) {
  const auto good = Bytes(dir_ / "good.png");
  const auto jpg = Bytes(dir_ / "good.jpg");
  Write(dir_ / "truncated.png", good, good.size() / 2);
  Write(dir_ / "truncated.jpg", jpg, jpg.size() / 2);
  Write(dir_ / "empty.png", good, 0);
  std::ofstream(dir_ / "text.png") << "this is not an image\n";
  auto zero = good;
  zero[16] = zero[17] = zero[18] = zero[19] = 0;  // IHDR width = 0
  Write(dir_ / "zero.png", zero, zero.size());
  auto huge = good;
  huge[16] = 0;
  huge[17] = 1;
  huge[18] = 0x86;
  huge[19] = 0xA0;  // width = 100000
  Write(dir_ / "huge.png", huge, huge.size());
  auto corrupt = good;
  for (std::size_t i = 60; i < corrupt.size() - 20; ++i) corrupt[i] ^= 0x5A;
  Write(dir_ / "corrupt.png", corrupt, corrupt.size());

  const char* bad[] = {"missing.png", "truncated.png", "truncated.jpg", "empty.png",
                       "text.png",    "zero.png",      "huge.png",      "corrupt.png"};
  std::string args = "features --json " + P("good.png");
  for (const char* b : bad) args += " " + P(b);
  args += " " + P("good.bmp");
  const CliResult r = RunMdock(args);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(CountLines(r.out), 2) << r.out;  // the two good files
  EXPECT_EQ(CountLines(r.err), static_cast<int>(std::size(bad))) << r.err;
  for (const char* b : bad)
    EXPECT_NE(r.err.find(P(b) + ": "), std::string::npos) << b << "\n" << r.err;
  EXPECT_NE(r.err.find("truncated PNG"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("truncated JPEG"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("zero size"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("too large"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not a PNG, JPEG, BMP or PPM image"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no such file"), std::string::npos) << r.err;
}

TEST_F(FeaturesCommand, APpmHeaderOfAbsurdSizeIsRefusedWithoutOverflow) {
  // W * H * 3 * 2 would overflow int64 (undefined behaviour) before any check of the size.
  std::ofstream(dir_ / "overflow.ppm") << "P6\n9223372036854775807 9223372036854775807\n65535\nxx";
  std::ofstream(dir_ / "wide.ppm") << "P6\n99999999 2\n255\nxx";
  const CliResult r = RunMdock("features " + P("overflow.ppm") + " " + P("wide.ppm"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(CountLines(r.err), 2) << r.err;
  EXPECT_NE(r.err.find(P("overflow.ppm") +
                       ": PPM/PGM header: 9223372036854775807 x 9223372036854775807 px is beyond "
                       "16777216 px a side"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(P("wide.ppm") + ": PPM/PGM header: 99999999 x 2 px"), std::string::npos)
      << r.err;
}

TEST_F(FeaturesCommand, APnmHeaderIsReadAsOpenCvReadsItAndShortPixelDataIsRefused) {
  // OpenCV's PxM reader ends a number at any character and consumes it, so "882#855257"
  // is 882 wide and 855257 high there (a '#' right after digits starts no comment): the
  // check must see the size OpenCV would allocate (a fuzz finding: 52 bytes that decoded
  // to hundreds of MB).
  std::ofstream(dir_ / "bomb.pbm") << "P4 882#855257P3 8\n6 5\n";
  // Within the size caps but far more pixels than the file holds: refused unread.
  std::ofstream(dir_ / "short.pbm") << "P4 4000#5000\n" << std::string(100, '\xff');
  std::ofstream(dir_ / "short.pgm") << "P5\n# a comment line\n640 480\n255\n"
                                    << std::string(1000, 'x');
  // A comment line between the fields, and the data in full: decodes.
  std::ofstream(dir_ / "ok.pgm") << "P5\n# a comment line\n8 8\n255\n" << std::string(64, 'x');
  const CliResult r = RunMdock("features " + P("bomb.pbm") + " " + P("short.pbm") + " " +
                               P("short.pgm") + " " + P("ok.pgm"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(CountLines(r.err), 3) << r.err;
  EXPECT_NE(r.err.find(P("bomb.pbm") + ": image too large (882x855257;"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(P("short.pbm") + ": truncated PPM/PGM (pixel data short)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(P("short.pgm") + ": truncated PPM/PGM (pixel data short)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find(P("ok.pgm")), std::string::npos) << r.err;
}

TEST_F(FeaturesCommand, VideoGivesOneLinePerFrame) {
  const std::string video = P("clip.avi");
  cv::VideoWriter writer(video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10,
                         cv::Size(640, 480));
  ASSERT_TRUE(writer.isOpened());
  for (int i = 0; i < 5; ++i) writer.write(CheckerFrame(301 + 3 * i, 201));
  writer.release();
  const CliResult r = RunMdock("features --json --track " + video);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(CountLines(r.out), 5);
  std::istringstream lines(r.out);
  std::string line;
  int frame = 0;
  while (std::getline(lines, line)) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_EQ(j["frame"].get<int>(), frame);
    EXPECT_TRUE(j["found"].get<bool>());
    EXPECT_NEAR(j["uh"].get<double>(), 300.5 + 3 * frame, 1.0);
    if (frame > 0) EXPECT_TRUE(j["tracked"].get<bool>());
    ++frame;
  }
}

TEST_F(FeaturesCommand, CorruptVideoIsReported) {
  std::ofstream(dir_ / "bad.mp4") << "not a video at all";
  const CliResult r = RunMdock("features " + P("bad.mp4") + " " + P("good.png"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(P("bad.mp4") + ": "), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("good.png"), std::string::npos);
}

TEST_F(FeaturesCommand, OverlayIsWrittenAsAnImage) {
  const std::string out = (dir_ / "overlays").string();
  const CliResult r = RunMdock("features --overlay " + out + " " + P("good.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cv::Mat overlay = cv::imread(out + "/good_overlay.png");
  ASSERT_FALSE(overlay.empty());
  EXPECT_EQ(overlay.size(), cv::Size(640, 480));
  // The chosen group is drawn in black on the crossing.
  const cv::Vec3b at = overlay.at<cv::Vec3b>(197, 297);  // a square centre off the line
  EXPECT_EQ(at, cv::Vec3b(0, 0, 0));
}

TEST_F(FeaturesCommand, BadConfigStopsBeforeAnyImage) {
  std::ofstream(dir_ / "bad.yaml") << "detector:\n  min_group_size: 0\n  dominance_ratio: 9\n";
  const CliResult r = RunMdock("features --config " + P("bad.yaml") + " " + P("good.png"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(CountLines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("detector.min_group_size"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("detector.dominance_ratio"), std::string::npos) << r.err;
}

TEST_F(FeaturesCommand, ReferenceAndFastAgree) {
  const CliResult a = RunMdock("features --json --impl reference " + P("good.jpg"));
  const CliResult b = RunMdock("features --json --impl fast " + P("good.jpg"));
  ASSERT_EQ(a.exit_code, 0);
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  for (const char* k : {"uh", "vh", "kh", "su", "ng"}) EXPECT_EQ(ja[k], jb[k]) << k;
}

TEST_F(FeaturesCommand, RawFramesAreTheSamePicturesAsTheImages) {
  // Two frames of the checker as raw BGR888, one truncated file, one missing.
  const cv::Mat frame = CheckerFrame();
  {
    std::ofstream out(P("two.bgr"), std::ios::binary);
    for (int i = 0; i < 2; ++i)
      out.write(reinterpret_cast<const char*>(frame.data),
                static_cast<std::streamsize>(frame.total() * 3));
  }
  const CliResult raw =
      RunMdock("features --json --frames " + P("two.bgr") + " --frame-format bgr888");
  ASSERT_EQ(raw.exit_code, 0) << raw.err;
  const CliResult image = RunMdock("features --json " + P("good.png"));
  ASSERT_EQ(image.exit_code, 0) << image.err;
  std::istringstream lines(raw.out);
  std::string line;
  int frames = 0;
  const auto from_image = nlohmann::json::parse(image.out);
  while (std::getline(lines, line)) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_EQ(j["frame"].get<int>(), frames++);
    for (const char* k : {"found", "uh", "vh", "kh", "su", "kh_corrected", "ng"})
      EXPECT_EQ(j[k], from_image[k]) << k;
  }
  EXPECT_EQ(frames, 2);
  std::ofstream(P("short.bgr")) << "abc";
  const CliResult bad = RunMdock("features --frames " + P("short.bgr") + " --frame-format bgr888");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(
      bad.err,
      "mdock features: --frames " + P("short.bgr") +
          " (raw bgr888 frames of 640x480): 3 bytes is not a whole number of 921600-byte frames\n");
  EXPECT_TRUE(bad.out.empty()) << bad.out;
  EXPECT_EQ(RunMdock("features --frames " + P("missing.raw")).exit_code, 2);
  EXPECT_EQ(RunMdock("features --frames " + P("two.bgr") + " " + P("good.png")).exit_code,
            2);  // one or the other
}

TEST_F(FeaturesCommand, UsageErrorsAreNonZero) {
  EXPECT_NE(RunMdock("features").exit_code, 0);
  EXPECT_NE(RunMdock("features --impl quantum " + P("good.png")).exit_code, 0);
  EXPECT_NE(RunMdock("nosuchcommand").exit_code, 0);
  EXPECT_EQ(RunMdock("features --help").exit_code, 0);
}

}  // namespace
}  // namespace mdock::testing
