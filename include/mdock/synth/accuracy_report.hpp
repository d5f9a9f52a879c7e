// The detector's accuracy on a corpus with ground truth, as tables: found rate by colour
// (red paint, green paint, pair), by imaged border tilt and by width su; false positives on
// negatives and decoys; median errors of uh, vh and su; the reference and fast detectors
// compared frame by frame. `mdock accuracy` prints it; the tests check it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mdock/synth/benchmark_scene.hpp"
#include "mdock/vision/detection.hpp"

namespace mdock::synth {

enum class FrameKind : std::uint8_t { kPositive, kNegative, kDecoy };

struct FrameRecord {
  FrameKind kind = FrameKind::kPositive;
  std::string red, green;  // paint ids (positives and decoys)
  std::string photo;       // background (photo file or synthetic style)
  Decoy decoy = Decoy::kNone;
  double tilt_deg = 0;    // GroundTruth::max_border_tilt_rad in degrees
  double su_true_px = 0;  // GroundTruth::su_px
  double uh_true_px = 0, vh_true_px = 0;
  // Real world: how much darker the plate's darkest lit part is than its brightest (0 even,
  // 0.5 half), and the white-balance error's colour cast |ln((R/G) / (B/G))| of the frame
  // (0 none, 0.2 about 20 % more red than blue); negative when not applicable.
  double light_unevenness = -1;
  double cast = -1;
  vision::DetectStatus fast = vision::DetectStatus::kNoCandidates;
  vision::DetectStatus reference = vision::DetectStatus::kNoCandidates;
  bool same = true;  // reference and fast gave the same detection (every field but the time)
  double uh_px = 0, vh_px = 0;  // the fast detector's, when found
  double su_px = 0;             // as the detector gives it (sub-pixel ends: not a whole number)
};

// Tilt bins (deg) and width bins (su, px) of the tables: [lo, next lo), the last open.
inline constexpr double kTiltBinEdgesDeg[] = {0, 10, 20, 30, 45};
inline constexpr double kWidthBinEdgesPx[] = {0, 10, 12, 16, 24};
// The synthetic corpus's regime (detector_accuracy_test): the colour tables within it.
inline constexpr double kFairMaxTiltDeg = 20;
inline constexpr double kFairMinSuPx = 24;
inline constexpr double kUnevennessBinEdges[] = {0, 0.1, 0.3, 0.5};
inline constexpr double kCastBinEdges[] = {0, 0.05, 0.1, 0.2};

struct AccuracySummary {
  int positives = 0, found = 0;
  int negatives = 0, negative_hits = 0;
  int decoys = 0, decoy_hits = 0;
  int frames = 0, same = 0;  // reference and fast identical
  double median_du_px = 0, median_dv_px = 0;
  double median_su_rel_err = 0;  // |su - su_true| / su_true
};

AccuracySummary Summarise(const std::vector<FrameRecord>& records);

// `records` that pass `keep`, summarised (for a subset's rate).
template <class Keep>
AccuracySummary SummariseIf(const std::vector<FrameRecord>& records, Keep keep) {
  std::vector<FrameRecord> subset;
  for (const FrameRecord& r : records)
    if (keep(r)) subset.push_back(r);
  return Summarise(subset);
}

// The tables as text; title is the first line (corpus, seed, sizes).
std::string FormatAccuracyTables(const std::vector<FrameRecord>& records, const std::string& title);

// One CSV line per frame (header first), for plots and for comparing runs.
std::string FormatAccuracyCsv(const std::vector<FrameRecord>& records);

}  // namespace mdock::synth
