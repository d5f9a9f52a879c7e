// What the detector found in one frame, with the quality of the measurement.
#pragma once

#include <cstdint>

namespace mdock::vision {

enum class DetectStatus : std::uint8_t {
  kFound,
  kInvalidImage,        // the view failed ImageView::Check()
  kNoCandidates,        // no pixel passed the four-pixel check
  kGroupTooSmall,       // the largest group has NG < TN
  kTooFewBorderPoints,  // H_GS not traced on both sides of Ih
  kPoorBorderFit,       // the border points do not lie on one line (fit RMS too large), or
                        // that line is steeper than max_border_tilt_deg
  kNotAChecker,         // a block holds a pixel of the other colour, or no plate lies beside
                        // the checker (DetectorParams::check_blocks)
};

const char* ToString(DetectStatus status);

// The image features of the benchmark (uh, kh, su) and how they were measured.
// Image coordinates are pixel indices: pixel (u, v) has its centre at (u, v), u to the
// right, v down; the border between columns c - 1 and c lies at u = c - 0.5.
struct Detection {
  DetectStatus status = DetectStatus::kNoCandidates;
  bool found() const { return status == DetectStatus::kFound; }

  double uh_px = 0.0;  // Ih, the midpoint of H_GS (mean of the candidate squares' centres)
  double vh_px = 0.0;
  double kh = 0.0;     // imaged slope of H_GS, dv/du (eq. 5)
  double su_px = 0.0;  // horizontal length of H_GS: between its ends, each where the
                       // red/green contrast across the fitted border falls to half its
                       // level near the end (DetectorParams::subpixel_ends), else the
                       // columns from the leftmost to the rightmost lateral border point

  // su is between the sub-pixel ends (else the columns of border points: the ends were
  // not both seen, or subpixel_ends is off; on the real-world corpus such an su was 5 % or
  // more off on 44 of 46 finds, where the trace had stopped early).
  bool su_subpixel = false;

  int ng = 0;               // NG, pixel points in the chosen candidate group: four per
                            // passing check (its "sub-team", section 3.4)
  int num_candidates = 0;   // corner pixels that passed the four-pixel check
  int check_offset_px = 0;  // the check's offset in the search that gave them: the
                            // parameters' check_offset_px, or small_check_offset_px when
                            // no group was large enough at the first
  int num_groups = 0;       // candidate groups formed
  int border_left = 0;      // lateral border points found left and right of Ih
  int border_right = 0;
  double fit_rms_px = 0.0;  // RMS of v residuals about the fitted H_GS line

  // The vertical border (between the red and green columns, through Ih), traced row by
  // row above and below H_GS once the benchmark is found. With no camera roll it images
  // vertical at uh = u0 whatever the benchmark's yaw; a camera roll r turns the whole
  // image, adding r to atan(kh) and -r to atan(kv) (v points down), so the angle between
  // the two borders is what roll cannot change.
  double kv = 0.0;                   // du/dv of the vertical border at Ih (the fit
                                     // u = a + kv (v - vh)); 0 when not measured (too
                                     // few points on either side, or fit RMS too large)
  bool kv_measured = false;          // kv is a fit (else 0: not measured)
  int vertical_points = 0;           // vertical border points found, above plus below
  double vertical_fit_rms_px = 0.0;  // RMS of u residuals (when both sides had enough)
  // kh measured from the perpendicular of the vertical border: tan(atan(kh) + atan(kv)).
  // Equals kh when kv was not measured. A pure image quantity: it cancels the camera's roll
  // only where the unrolled camera images verticals vertical (the centre column of a
  // camera tilted about its X axis); control::FeaturesFromDetection corrects for the
  // perspective of a tilted camera elsewhere.
  double kh_roll_corrected = 0.0;
  // The white balance the colour rule was adapted to (DetectorParams::white_balance): the
  // gains on R and B, 1 and 1 for none.
  double white_balance_r = 1.0;
  double white_balance_b = 1.0;
  bool capacity_exceeded = false;  // candidates or groups beyond the fixed capacity were dropped
  bool tracked = false;            // found inside the tracking window (no full-frame search)
  bool second_look = false;        // found by the second look, against the plate
                                   // (DetectorParams::second_look)
  double time_us = 0.0;            // wall time of the call
};

}  // namespace mdock::vision
