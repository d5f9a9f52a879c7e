// The real-world scene generator (mdock/synth/real_world.hpp): its data files, their
// errors, the camera model's light and noise, and reproducibility.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "mdock/synth/real_world.hpp"

namespace {

namespace fs = std::filesystem;
using mdock::synth::IlluminantRgb;
using mdock::synth::RealWorldLibrary;
using mdock::synth::RealWorldOptions;
using mdock::synth::RealWorldSpec;

const std::string kPaints = MDOCK_SOURCE_DIR "/data/real_world/paints.csv";
const std::string kBackgrounds = MDOCK_SOURCE_DIR "/data/real_world/backgrounds.csv";

std::string TempFile(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  std::ofstream(p) << text;
  return p.string();
}

// A library of the shipped paints and one flat grey "photo" of the given 8-bit level.
RealWorldLibrary FlatLibrary(int level) {
  RealWorldLibrary lib;
  std::string error;
  EXPECT_TRUE(mdock::synth::LoadPaints(kPaints, &lib, &error)) << error;
  mdock::synth::BackgroundPhoto photo;
  photo.path = "flat.png";
  photo.bgr = cv::Mat(600, 800, CV_8UC3, cv::Scalar::all(level));
  lib.photos.push_back(photo);
  return lib;
}

TEST(RealWorldPaints, ShippedTableLoadsWithSourcesAndAReferencePair) {
  RealWorldLibrary lib;
  std::string error;
  ASSERT_TRUE(mdock::synth::LoadPaints(kPaints, &lib, &error)) << error;
  EXPECT_GE(lib.reds.size(), 5u);
  EXPECT_GE(lib.greens.size(), 5u);
  int reference = 0;
  for (const auto* family : {&lib.reds, &lib.greens}) {
    for (const auto& p : *family) {
      EXPECT_FALSE(p.source.empty()) << p.id;
      reference += p.reference ? 1 : 0;
    }
  }
  EXPECT_EQ(reference, 2);
}

TEST(RealWorldPaints, BadFieldIsNamedWithItsLine) {
  const std::string path = TempFile("paints_bad.csv",
                                    "# comment\nid,family,kind,r,g,b,name,source\n"
                                    "a,red,paint,200,30,30,A,somewhere\n"
                                    "b,green,paint,30,300,30,B,somewhere\n");
  RealWorldLibrary lib;
  std::string error;
  EXPECT_FALSE(mdock::synth::LoadPaints(path, &lib, &error));
  EXPECT_NE(error.find(path + ":4: field 'g'"), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos);
  fs::remove(path);
}

TEST(RealWorldBackgrounds, MissingDirectoryIsNamedWithItsPackage) {
  const std::string path = TempFile(
      "backgrounds_missing.csv", "path,package,scene\n/nonexistent-mdock-dir/x.jpg,some-pkg,a\n");
  RealWorldLibrary lib;
  std::string error;
  EXPECT_FALSE(mdock::synth::LoadBackgrounds(path, &lib, &error));
  EXPECT_EQ(error.rfind("/nonexistent-mdock-dir: missing directory", 0), 0u) << error;
  EXPECT_NE(error.find("some-pkg"), std::string::npos) << error;
  fs::remove(path);
}

TEST(RealWorldIlluminant, DaylightIsNeutralTungstenIsWarm) {
  const auto d65 = IlluminantRgb(6504);
  for (double c : d65) EXPECT_NEAR(c, 1.0, 1e-12);
  const auto tungsten = IlluminantRgb(2700);
  EXPECT_GT(tungsten[0], 1.3);  // red-rich
  EXPECT_LT(tungsten[2], 0.6);  // blue-poor
  const auto shade = IlluminantRgb(10000);
  EXPECT_LT(shade[0], 1.0);
  EXPECT_GT(shade[2], 1.0);
}

// Shot noise: in linear light the variance grows with the signal (sigma^2 = e + read^2
// electrons). (In 8-bit sRGB codes it does not: the encoding's slope, steepest near black,
// about cancels the growth.)
TEST(RealWorldCamera, NoiseVarianceGrowsWithBrightness) {
  RealWorldSpec spec;
  spec.scene.with_benchmark = false;
  spec.scene.seed = 5;
  spec.full_well_e = 2000;
  spec.read_noise_e = 3;
  double variance[2] = {}, mean_e[2] = {};
  const int levels[2] = {40, 200};
  for (int i = 0; i < 2; ++i) {
    const RealWorldLibrary lib = FlatLibrary(levels[i]);
    const cv::Mat f = mdock::synth::RenderRealWorld(spec, lib).bgr;
    std::vector<double> g;
    for (int v = 0; v < f.rows; ++v)
      for (int u = 0; u < f.cols; ++u) {
        const double c = f.at<cv::Vec3b>(v, u)[1] / 255.0;
        g.push_back(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
      }
    double m = 0, m2 = 0;
    for (double x : g) m += x;
    m /= static_cast<double>(g.size());
    for (double x : g) m2 += (x - m) * (x - m);
    variance[i] = m2 / static_cast<double>(g.size()) * spec.full_well_e * spec.full_well_e;
    mean_e[i] = m * spec.full_well_e;
  }
  // Electrons: about e + read^2 (8-bit quantisation adds a little, most in the dark).
  for (int i = 0; i < 2; ++i) {
    const double expected = mean_e[i] + spec.read_noise_e * spec.read_noise_e;
    EXPECT_NEAR(variance[i], expected, 0.25 * expected) << levels[i];
  }
  EXPECT_GT(variance[1], 10 * variance[0]);
}

TEST(RealWorldCorpus, SameSeedSameFramesAndEveryPositiveFair) {
  RealWorldLibrary lib = FlatLibrary(128);
  RealWorldOptions o;
  o.positives = 20;
  o.negatives = 3;
  o.decoys = 5;
  o.seed = 99;
  const auto a = mdock::synth::MakeRealWorldCorpus(o, lib);
  const auto b = mdock::synth::MakeRealWorldCorpus(o, lib);
  ASSERT_EQ(a.size(), 28u);
  int positives = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(mdock::synth::Describe(a[i], lib), mdock::synth::Describe(b[i], lib));
    const auto fa = mdock::synth::RenderRealWorld(a[i], lib);
    const auto fb = mdock::synth::RenderRealWorld(b[i], lib);
    ASSERT_EQ(fa.bgr.size(), fb.bgr.size());
    EXPECT_EQ(cv::norm(fa.bgr, fb.bgr, cv::NORM_INF), 0.0) << i;
    if (!fa.truth.present) continue;
    ++positives;
    EXPECT_GE(fa.truth.su_px, o.min_su_px - 1e-9) << mdock::synth::Describe(a[i], lib);
    EXPECT_LE(fa.truth.max_border_tilt_rad, o.max_border_tilt_deg * 3.14159265358979 / 180 + 1e-9);
    EXPECT_GE(fa.truth.plate_margin_px, 4.0);
  }
  EXPECT_EQ(positives, 20);
  o.seed = 100;
  const auto c = mdock::synth::MakeRealWorldCorpus(o, lib);
  EXPECT_NE(mdock::synth::Describe(a[0], lib), mdock::synth::Describe(c[0], lib));
}

// The shipped photos, where their packages are installed (tools/install-deps.sh).
TEST(RealWorldBackgrounds, ShippedListLoads) {
  RealWorldLibrary lib;
  std::string error;
  ASSERT_TRUE(mdock::synth::LoadBackgrounds(kBackgrounds, &lib, &error)) << error;
  EXPECT_GE(lib.photos.size(), 20u);
  for (const auto& p : lib.photos) {
    EXPECT_LE(std::max(p.bgr.cols, p.bgr.rows), mdock::synth::kMaxPhotoSidePx) << p.path;
    EXPECT_EQ(p.bgr.type(), CV_8UC3) << p.path;
  }
}

}  // namespace
