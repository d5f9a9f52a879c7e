// The detector on a small real-world corpus (mdock/synth/real_world.hpp, issue #13): the
// accuracy tables are produced and add up, and what holds for today's detector holds: no
// false positive on real photographs or decoys, the reference and fast detectors identical
// on every frame, the pure (reference) colours found at the tilts and widths the synthetic
// corpus covers, and real paints over the whole range found far more often than the
// paper's rule finds them. The target (>= 99 % of real-paint positives with su
// >= 10 px and tilt <= 45 deg) is printed, not asserted: the detector misses it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "mdock/synth/accuracy_report.hpp"
#include "mdock/synth/real_world.hpp"
#include "mdock/vision/detector.hpp"

namespace {

using mdock::synth::FrameKind;
using mdock::synth::FrameRecord;
using mdock::synth::RealWorldLibrary;
using mdock::synth::RealWorldOptions;
using mdock::vision::Detection;
using mdock::vision::Detector;
using mdock::vision::DetectorImpl;
using mdock::vision::DetectorParams;
using mdock::vision::DetectStatus;

const RealWorldLibrary& Library() {
  static const RealWorldLibrary lib = [] {
    RealWorldLibrary l;
    std::string error;
    if (!mdock::synth::LoadPaints(MDOCK_SOURCE_DIR "/data/real_world/paints.csv", &l, &error) ||
        !mdock::synth::LoadBackgrounds(MDOCK_SOURCE_DIR "/data/real_world/backgrounds.csv", &l,
                                       &error)) {
      ADD_FAILURE() << error;
    }
    return l;
  }();
  return lib;
}

mdock::vision::ImageView BgrView(const cv::Mat& bgr) {
  return mdock::vision::ImageView::Packed(bgr.data, bgr.cols, bgr.rows,
                                          mdock::vision::PixelFormat::kBgr888);
}

std::vector<FrameRecord> Measure(const RealWorldOptions& o,
                                 const DetectorParams& params = DetectorParams{}) {
  const RealWorldLibrary& lib = Library();
  Detector fast(params, DetectorImpl::kFast);
  Detector reference(params, DetectorImpl::kReference);
  std::vector<FrameRecord> out;
  for (const auto& spec : mdock::synth::MakeRealWorldCorpus(o, lib)) {
    const auto f = mdock::synth::RenderRealWorld(spec, lib);
    const Detection a = fast.Detect(BgrView(f.bgr));
    const Detection b = reference.Detect(BgrView(f.bgr));
    FrameRecord r;
    r.kind = f.truth.present         ? FrameKind::kPositive
             : f.spec.with_benchmark ? FrameKind::kDecoy
                                     : FrameKind::kNegative;
    r.red = lib.reds[spec.red].id;
    r.green = lib.greens[spec.green].id;
    r.photo = std::to_string(spec.photo);
    r.decoy = f.spec.decoy;
    r.tilt_deg = f.truth.max_border_tilt_rad * 57.29577951308232;
    r.su_true_px = f.truth.su_px;
    r.uh_true_px = f.truth.uh_px;
    r.vh_true_px = f.truth.vh_px;
    r.fast = a.status;
    r.reference = b.status;
    r.same = a.status == b.status && a.uh_px == b.uh_px && a.vh_px == b.vh_px && a.kh == b.kh &&
             a.su_px == b.su_px && a.ng == b.ng;
    r.light_unevenness = mdock::synth::LightUnevenness(spec);
    r.cast = mdock::synth::WhiteBalanceCast(spec);
    r.uh_px = a.uh_px;
    r.vh_px = a.vh_px;
    r.su_px = a.su_px;
    if (r.kind != FrameKind::kPositive && a.found())
      ADD_FAILURE() << "false positive on " << mdock::synth::Describe(spec, lib);
    out.push_back(r);
  }
  return out;
}

TEST(RealWorldAccuracy, TablesAddUpAndTodaysGuaranteesHold) {
  RealWorldOptions o;
  o.positives = 120;
  o.negatives = 44;  // every photo twice
  o.decoys = 20;
  o.seed = 7;
  const std::vector<FrameRecord> records = Measure(o);
  const std::string tables = mdock::synth::FormatAccuracyTables(records, "test corpus, seed 7");
  std::fputs(tables.c_str(), stdout);
  for (const char* section :
       {"positives found", "false positives: negatives", "by imaged border tilt (deg)",
        "by width su (px)", "by uneven light", "by white-balance cast", "by red paint",
        "by green paint", "by colour pair", "by background"}) {
    EXPECT_NE(tables.find(section), std::string::npos) << section;
  }
  const auto all = mdock::synth::Summarise(records);
  EXPECT_EQ(all.positives, 120);
  EXPECT_EQ(all.negatives, 44);
  EXPECT_EQ(all.decoys, 20);
  EXPECT_EQ(all.same, all.frames);
  EXPECT_EQ(all.negative_hits, 0);
  EXPECT_EQ(all.decoy_hits, 0);
  // Every positive falls in exactly one tilt bin and one width bin.
  int tilt_total = 0, width_total = 0, tilt_found = 0, width_found = 0;
  const int kTiltBins = static_cast<int>(std::size(mdock::synth::kTiltBinEdgesDeg));
  for (int b = 0; b < kTiltBins; ++b) {
    const double lo = mdock::synth::kTiltBinEdgesDeg[b];
    const double hi = b + 1 < kTiltBins ? mdock::synth::kTiltBinEdgesDeg[b + 1] : 1e9;
    const auto s = mdock::synth::SummariseIf(records, [&](const FrameRecord& r) {
      return r.kind == FrameKind::kPositive && r.tilt_deg >= lo && r.tilt_deg < hi;
    });
    tilt_total += s.positives;
    tilt_found += s.found;
  }
  const int kWidthBins = static_cast<int>(std::size(mdock::synth::kWidthBinEdgesPx));
  for (int b = 0; b < kWidthBins; ++b) {
    const double lo = mdock::synth::kWidthBinEdgesPx[b];
    const double hi = b + 1 < kWidthBins ? mdock::synth::kWidthBinEdgesPx[b + 1] : 1e9;
    const auto s = mdock::synth::SummariseIf(records, [&](const FrameRecord& r) {
      return r.kind == FrameKind::kPositive && r.su_true_px >= lo && r.su_true_px < hi;
    });
    width_total += s.positives;
    width_found += s.found;
  }
  EXPECT_EQ(tilt_total, all.positives);
  EXPECT_EQ(width_total, all.positives);
  EXPECT_EQ(tilt_found, all.found);
  EXPECT_EQ(width_found, all.found);
  // Nothing below the corpus's su >= 10 px.
  EXPECT_EQ(mdock::synth::SummariseIf(records,
                                      [](const FrameRecord& r) {
                                        return r.kind == FrameKind::kPositive && r.su_true_px < 10;
                                      })
                .positives,
            0);
}

// Real paints over the corpus's whole range (su from 10 px, border tilt to 45 deg): the
// paints model with the rotated check, the small offset and the block check finds far more
// than the paper's rule and axis-aligned check did, steep and narrow ones included, with
// no false positive; su within about 1 % (sub-pixel ends by area).
TEST(RealWorldAccuracy, PaintsSteepViewsAndNarrowBenchmarksAreFound) {
  RealWorldOptions o;
  o.positives = 300;
  o.negatives = 60;
  o.decoys = 40;
  o.seed = 31;
  o.reference_fraction = 0.0;
  const std::vector<FrameRecord> records = Measure(o);
  std::fputs(mdock::synth::FormatAccuracyTables(records, "real paints, seed 31").c_str(), stdout);
  const auto all = mdock::synth::Summarise(records);
  const auto steep = mdock::synth::SummariseIf(records, [](const FrameRecord& r) {
    return r.kind == FrameKind::kPositive && r.tilt_deg >= 30;
  });
  const auto narrow = mdock::synth::SummariseIf(records, [](const FrameRecord& r) {
    return r.kind == FrameKind::kPositive && r.su_true_px < 16;
  });
  EXPECT_EQ(all.negative_hits + all.decoy_hits, 0);
  EXPECT_EQ(all.same, all.frames);
  // Measured: 222/300 found, 77 with tilt >= 30 deg, 34 with su < 16 px (offsets 8,
  // 12, 6 and 4; 210, 76 and 34 at 8, 6 and 4 before the ends were sought beyond the
  // trace); median |su| error 0.99 % (su's ends by area, along the vertical border).
  EXPECT_GE(all.found, 210);
  EXPECT_GE(steep.found, 72);
  EXPECT_GE(narrow.found, 30);
  EXPECT_LT(all.median_su_rel_err, 0.015);
  EXPECT_LT(all.median_du_px, 0.15);
  EXPECT_LT(all.median_dv_px, 0.15);
  // su reaches the blocks' ends where a fading paint stops the border trace short: finds
  // with su more than 20 % off, 1 (7 with the ends sought only a few columns
  // beyond the trace's, su then from the trace's columns).
  int far_off = 0;
  for (const FrameRecord& r : records) {
    far_off += r.kind == FrameKind::kPositive && r.fast == DetectStatus::kFound &&
               std::fabs(r.su_px - r.su_true_px) > 0.2 * r.su_true_px;
  }
  std::printf("finds with su more than 20 %% off: %d\n", far_off);
  EXPECT_LE(far_off, 2);
  // The paper's rule and check on the same frames.
  DetectorParams paper;
  paper.colours = "paper";
  paper.rotated_check = false;
  paper.small_check_offset_px = 0;
  paper.large_check_offset_px = 0;
  paper.subpixel_ends = false;
  paper.check_blocks = false;
  paper.second_look = false;
  const auto before = mdock::synth::Summarise(Measure(o, paper));
  std::printf("paints model %d/%d, paper's rule %d/%d\n", all.found, all.positives, before.found,
              before.positives);
  EXPECT_GE(all.found, before.found + 100);  // measured: 78/300 with the paper's
  // The second look (DetectorParams::second_look) on the same frames: the pale and dark
  // greens found against their plate, nothing more taken for the benchmark.
  DetectorParams second;
  second.second_look = true;
  const auto with_second = mdock::synth::Summarise(Measure(o, second));
  std::printf("with the second look %d/%d, fp %d + %d\n", with_second.found, with_second.positives,
              with_second.negative_hits, with_second.decoy_hits);
  EXPECT_EQ(with_second.negative_hits + with_second.decoy_hits, 0);
  EXPECT_GE(with_second.found, all.found + 40);  // measured: 273 (+51)
}

// The reference colours (the synthetic corpus's printed red and green) under the real-world
// camera and light, at the tilts (<= 20 deg) and widths (>= 24 px) the synthetic accuracy
// test covers: today's detector finds them, and measures them as well as there.
TEST(RealWorldAccuracy, PureColoursAreFoundWhereTheSyntheticCorpusIs) {
  RealWorldOptions o;
  o.positives = 60;
  o.negatives = 0;
  o.decoys = 0;
  o.seed = 8;
  o.reference_fraction = 1.0;
  o.min_width_px = 24;
  o.min_su_px = 24;
  o.max_roll_deg = 25;
  o.max_border_tilt_deg = 20;
  const std::vector<FrameRecord> records = Measure(o);
  std::fputs(mdock::synth::FormatAccuracyTables(records, "reference colours, seed 8").c_str(),
             stdout);
  const auto s = mdock::synth::Summarise(records);
  EXPECT_EQ(s.positives, 60);
  EXPECT_EQ(s.found, s.positives);  // measured: 60/60
  EXPECT_LT(s.median_du_px, 0.3);
  EXPECT_LT(s.median_dv_px, 0.3);
}

}  // namespace
