// Parameters of the benchmark detector (section 3.1), with defaults and validation.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "mdock/util/fields.hpp"
#include "mdock/vision/colour_rule.hpp"

namespace mdock::vision {

struct DetectorParams {
  // Candidate check: pixel (u, v) red, (u + o, v) green, (u + o, v + o) red, (u, v + o) green.
  int check_offset_px = 8;
  // Steep views: also the check rotated by 45 deg, (u, v - a) and (u, v + a) one colour,
  // (u - a, v) and (u + a, v) the other, a = round(check_offset_px / sqrt 2), so that a
  // benchmark whose imaged borders are tilted up to 45 deg is found (the axis-aligned
  // check alone holds to about 20 deg).
  bool rotated_check = true;
  // TN: the chosen candidate group must hold at least this many pixel points (NG counts
  // four per passing check, so 32 means 8 passing squares).
  int min_group_size = 32;
  // Range: when no group reaches min_group_size, the search runs again at smaller
  // offsets, check_offset_px - small_check_offset_step_px, and so on down to
  // small_check_offset_px (0: never; 8, 2 and 4: at 6, then at 4), each until a group
  // reaches small_min_group_size: a benchmark too narrow for check_offset_px (su below
  // about 2 check_offset_px), or so blurred or pale that few squares pass at it, is found
  // at one of them.
  int small_check_offset_px = 4;
  int small_check_offset_step_px = 2;
  int small_min_group_size = 12;
  // ... and before the smaller ones, at large_check_offset_px (0, or not above
  // check_offset_px: never) with TN
  // min_group_size, axis-aligned only, where the search at check_offset_px had candidates:
  // a large benchmark so blurred, or imaged so skewed (a yawed plate seen from above turns
  // H_GS and not the vertical border), that the squares between its blurred borders are
  // too few at check_offset_px. (Not where it had none: on the bench's frames without the
  // benchmark that search cost 0.07 of the memory floor, for 7 more found of the
  // real-world corpus's 2000; nor turned, to keep the cost.)
  int large_check_offset_px = 12;
  // The offset searched after `offset_px` when no group reached its TN there (0: none
  // left): check_offset_px, then large_check_offset_px, then the smaller ones.
  int NextCheckOffsetPx(int offset_px) const {
    if (offset_px == check_offset_px && large_check_offset_px > check_offset_px) {
      return large_check_offset_px;
    }
    if (offset_px > check_offset_px) offset_px = check_offset_px;  // after the large one
    if (small_check_offset_px <= 0 || offset_px <= small_check_offset_px) return 0;
    const int next = offset_px - small_check_offset_step_px;
    return next > small_check_offset_px ? next : small_check_offset_px;
  }
  // TN of the search at `offset_px`: the paper's at check_offset_px and above.
  int MinGroupSizeAt(int offset_px) const {
    return offset_px >= check_offset_px ? min_group_size : small_min_group_size;
  }
  // H_GS is the border nearer the horizontal: a fitted |atan kh| beyond this is not it
  // (at 45 deg a checker and its colour-swapped twin turned by 90 deg look alike).
  double max_border_tilt_deg = 45.0;
  // Each block, looked at where the found geometry puts it (a 3 x 3 grid of plate points
  // at 0.25 to 0.65 of the checker's half-size), must hold no pixel of the other colour:
  // stripes and finer patterns that pass the checks at a small scale are not a checker.
  // check_plate: and beside the checker (at 1.2 of its half-width, 8 points) at most 2
  // pixels may be red or green: the benchmark sits on a plate, not on a wall of one of its
  // colours.
  bool check_blocks = true;
  // ... and the two blocks of each colour must look like one paint: their mean
  // chromaticities there (r, or g, over r + g + b; each block's points of its colour, 4 or
  // more) may differ by at most this (measured: positives at most 0.12 on the real-world
  // corpus but one, phthalo green in shade at 0.16, and 0.06 on the synthetic one; a
  // checker with one green block of plate colour under a green cast, 0.22).
  double max_block_chroma_difference = 0.15;
  bool check_plate = false;  // off: with green over red at 1.25 it only cost positives
  // Pale and dark paints: when the first look finds no benchmark, a second classifies
  // green by a wider wedge (second_look_green_over_red, _over_blue, _min_intensity) and
  // accepts what it finds only where the blocks stand out from their own plate: each
  // block's mean colour (its points of its colour, 4 or more), divided channel by channel
  // by the plate's (the median of up to 20 points around the checker at 1.2 of its
  // half-size, 8 or more of them in view), exceeds both other channels by
  // min_plate_contrast. The light falls on plate and blocks alike, so the test is the
  // blocks' colour as the plate's white balance sees it: a pastel green (RAL 6019) that
  // no fixed wedge tells from a white plate under a cast, or a moss green (RAL 6005) a
  // few counts above blue, passes; a "block" of plate colour, or of a wall's, does not.
  // Off by default, for its cost: on a frame where the first look finds nothing its
  // searches run again (some 33 us on a VGA frame with much red; the bench's AVX-512 cold
  // ratio 1.9 -> 2.5 of the memory floor, its 3 frames in 12 without the benchmark); on
  // the real-world corpus it finds 89 % where the first look alone finds 77 %, with no
  // false positive on 2200 photos and 600 decoys (README "In the real world"). A user
  // whose paint `mdock calibrate colours` cannot fit, or who must find any paint, turns
  // it on.
  bool second_look = false;
  double second_look_green_over_red = 1.09375;  // 35 / 32
  double second_look_green_over_blue = 1.0625;  // 34 / 32
  int second_look_green_min_intensity = 8;
  double min_plate_contrast = 1.12;
  // ... and the plate's brightest channel (its median) at least this, 0-255.
  int min_plate_intensity = 64;
  // The second look's green ratios adapted to the frame's white balance (as white_balance
  // does, from the frame's near-grey pixels; red's left as the first look's).
  bool second_look_white_balance = true;
  // su between sub-pixel ends of H_GS: along the fitted border, where the contrast between
  // the pixels border_offset_px + 1 rows above and below it falls to half its level near
  // the end (a plate around the checker has none), sought past the border points as far
  // as the contrast goes (README "The detector", step 6). Off: su counts the columns of
  // border points, which stops a pixel or two short of a blurred end.
  bool subpixel_ends = true;
  // A passing pixel joins the nearest group whose centroid lies within this distance
  // (Chebyshev, pixels); otherwise it starts a new group.
  int group_radius_px = 8;
  // Lateral border point: (u, v - b) and (u, v + b) are red and green (left of Ih) or
  // green and red (right of Ih).
  int border_offset_px = 2;
  // Rows searched above and below the border row predicted from the previous column.
  int border_search_rows = 4;
  // Columns in a row without a border point before a side's search stops.
  int border_max_gap_px = 2;
  // Each side of Ih must give at least this many border points, or H_GS is not seen.
  int min_border_points_per_side = 3;
  // The border points must fit a line to this RMS (pixels), or what was traced is not
  // one straight H_GS (stripes under perspective, clutter).
  double max_fit_rms_px = 1.2;
  // ... and to this fraction of su: on a benchmark a few pixels wide a fit 1 px off is no
  // straight border (finer stripes crossed at a slant give such fits).
  double max_fit_rms_per_su = 0.08;
  // Loose colour attributes (ColourRule). "paints": a ratio per pair of channels and a
  // minimum per colour, fitted to real paints under real light (`mdock calibrate colours`
  // fits them to a user's own benchmark); "paper": section 3.1's one dominance ratio and one
  // minimum intensity for every colour, for reproducing the paper.
  std::string colours = "paints";
  double dominance_ratio = 1.5;  // paper
  int min_intensity = 40;        // paper
  // paints: red exceeds green by red_over_green and blue by red_over_blue, green red by
  // green_over_red and blue by green_over_blue; multiples of 1/32 (rounded to them).
  double red_over_green = ColourRule{}.red_over_green_q5 / 32.0;
  double red_over_blue = ColourRule{}.red_over_blue_q5 / 32.0;
  double green_over_red = ColourRule{}.green_over_red_q5 / 32.0;
  double green_over_blue = ColourRule{}.green_over_blue_q5 / 32.0;
  int red_min_intensity = ColourRule{}.red_min;
  int green_min_intensity = ColourRule{}.green_min;
  // Adaptation to the light, each frame: the white balance of its near-grey pixels
  // (every white_balance_step_px-th pixel of every white_balance_step_px-th row), each gain
  // within [1 / white_balance_max_gain, white_balance_max_gain], folded into the ratios,
  // none of which then falls below 1.1 (vision/white_balance.hpp); `mdock calibrate
  // colours` fits the model on frames so corrected when it is on. Off by default: on the
  // real-world corpus the photos' own colours bias the estimate as much as it corrects.
  bool white_balance = false;
  double white_balance_max_gain = 2.0;
  int white_balance_step_px = 16;
  // Fixed capacities, so that a frame never allocates: candidate pixels kept and groups.
  int max_candidates = 8192;
  int max_groups = 512;
  // Tracking: the window around the previous Ih spans this many times the previous su
  // (and at least tracking_min_half_size_px) on each side.
  double tracking_window_scale = 1.5;
  int tracking_min_half_size_px = 48;

  // The one description of the fields (util/fields.hpp): names, ranges.
  template <class Archive>
  void Serialize(Archive& a) {
    using util::In;
    a.Field("check_offset_px", check_offset_px, In(1, 64));
    a.Field("rotated_check", rotated_check);
    a.Field("min_group_size", min_group_size, In(1, 1 << 20));
    a.Field("small_check_offset_px", small_check_offset_px, In(0, 64));
    a.Field("small_check_offset_step_px", small_check_offset_step_px, In(1, 64));
    a.Field("small_min_group_size", small_min_group_size, In(1, 1 << 20));
    a.Field("large_check_offset_px", large_check_offset_px, In(0, 64));
    a.Field("max_border_tilt_deg", max_border_tilt_deg, In(0.0, 90.0));
    a.Field("check_blocks", check_blocks);
    a.Field("max_block_chroma_difference", max_block_chroma_difference, In(0.0, 1.0));
    a.Field("check_plate", check_plate);
    a.Field("second_look", second_look);
    a.Field("second_look_green_over_red", second_look_green_over_red, In(1.0, 4.0));
    a.Field("second_look_green_over_blue", second_look_green_over_blue, In(1.0, 4.0));
    a.Field("second_look_green_min_intensity", second_look_green_min_intensity, In(0, 255));
    a.Field("min_plate_contrast", min_plate_contrast, In(1.0, 4.0));
    a.Field("min_plate_intensity", min_plate_intensity, In(0, 255));
    a.Field("second_look_white_balance", second_look_white_balance);
    a.Field("subpixel_ends", subpixel_ends);
    a.Field("group_radius_px", group_radius_px, In(1, 256));
    a.Field("border_offset_px", border_offset_px, In(1, 32));
    a.Field("border_search_rows", border_search_rows, In(0, 64));
    a.Field("border_max_gap_px", border_max_gap_px, In(0, 64));
    a.Field("min_border_points_per_side", min_border_points_per_side, In(1, 4096));
    a.Field("max_fit_rms_px", max_fit_rms_px, In(0.0, 1000.0));
    a.Field("max_fit_rms_per_su", max_fit_rms_per_su, In(0.0, 1000.0));
    static constexpr const char* kColourModels[] = {"paints", "paper"};
    a.Field("colours", colours, util::OneOf(kColourModels));
    a.Field("dominance_ratio", dominance_ratio, In(1.0, 4.0));
    a.Field("min_intensity", min_intensity, In(0, 255));
    a.Field("red_over_green", red_over_green, In(1.0, 4.0));
    a.Field("red_over_blue", red_over_blue, In(1.0, 4.0));
    a.Field("green_over_red", green_over_red, In(1.0, 4.0));
    a.Field("green_over_blue", green_over_blue, In(1.0, 4.0));
    a.Field("red_min_intensity", red_min_intensity, In(0, 255));
    a.Field("green_min_intensity", green_min_intensity, In(0, 255));
    a.Field("white_balance", white_balance);
    a.Field("white_balance_max_gain", white_balance_max_gain, In(1.0, 8.0));
    a.Field("white_balance_step_px", white_balance_step_px, In(1, 256));
    a.Field("max_candidates", max_candidates, In(1, 1 << 22));
    a.Field("max_groups", max_groups, In(1, 1 << 16));
    a.Field("tracking_window_scale", tracking_window_scale, In(0.5, 100.0));
    a.Field("tracking_min_half_size_px", tracking_min_half_size_px, In(8, 16384));
  }

  // Every problem, one message each, naming the field; empty when valid.
  std::vector<std::string> Validate() const { return util::ValidateFields(*this); }
  // The rule the `colours` model gives (the paper's blue test either way).
  ColourRule colour_rule() const {
    if (colours == "paper") return ColourRule::FromRatio(dominance_ratio, min_intensity);
    return ColourRule::FromRatios(red_over_green, red_over_blue, green_over_red, green_over_blue,
                                  red_min_intensity, green_min_intensity);
  }
  // The second look's: colour_rule() with its green test widened to the second look's
  // (each green ratio and the minimum the lesser of the two; red and blue the same).
  ColourRule second_look_rule() const {
    ColourRule r = colour_rule();
    const ColourRule green =
        ColourRule::FromRatios(1.0, 1.0, second_look_green_over_red, second_look_green_over_blue, 0,
                               second_look_green_min_intensity);
    r.green_over_red_q5 = std::min(r.green_over_red_q5, green.green_over_red_q5);
    r.green_over_blue_q5 = std::min(r.green_over_blue_q5, green.green_over_blue_q5);
    r.green_min = std::min(r.green_min, green.green_min);
    return r;
  }
};

}  // namespace mdock::vision
