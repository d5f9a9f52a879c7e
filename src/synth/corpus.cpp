#include <algorithm>
#include <cmath>

#include "mdock/synth/benchmark_scene.hpp"
#include "random.hpp"

namespace mdock::synth {

using detail::Random;

namespace {

constexpr double kDegToRad = 0.017453292519943295;
constexpr double kPlateMarginPx = 4;  // the whole plate this far inside the frame

void FrameSize(const CorpusOptions& o, Random& rng, SceneSpec& s) {
  s.width_px = 640;
  s.height_px = 480;
  if (!o.vary_frame_size) return;
  const double p = rng.Uniform();
  if (p < 0.15) {
    s.width_px = 320;
    s.height_px = 240;
  } else if (p < 0.30) {
    s.width_px = 800;
    s.height_px = 600;
  }
}

// Photometry and degradations over their full ranges.
void Degradations(Random& rng, SceneSpec& s) {
  s.gain = rng.Uniform(0.6, 1.3);
  s.cast_r = rng.Uniform(0.85, 1.15);
  s.cast_g = rng.Uniform(0.85, 1.15);
  s.cast_b = rng.Uniform(0.85, 1.15);
  s.blur_sigma_px = rng.Chance(0.15) ? 0.0 : rng.Uniform(0.0, 1.0);
  s.noise_sigma = rng.Chance(0.1) ? 0.0 : rng.Uniform(0.0, 6.0);
  s.jpeg_quality = rng.Chance(1.0 / 3.0) ? 0 : rng.Int(60, 95);
  s.background = rng.Int(0, kNumBackgrounds - 1);
  s.num_distractors = rng.Int(0, 6);
  s.seed = rng.Next();
}

}  // namespace

SceneSpec MakeFairPositive(const CorpusOptions& o, std::uint64_t seed) {
  Random rng(seed);
  SceneSpec s;
  FrameSize(o, rng, s);
  s.with_benchmark = true;
  s.decoy = Decoy::kNone;
  const double min_side = std::min(s.width_px, s.height_px);
  // The plate is 1.4 checker widths wide; beyond about 0.6 of the short side it cannot be
  // in view at every pose.
  const double max_w = std::max(o.min_width_px, std::min(o.max_width_px, 0.6 * min_side));
  bool ok = false;
  for (int attempt = 0; attempt < 1000 && !ok; ++attempt) {
    s.checker_width_px = rng.LogUniform(o.min_width_px, max_w);
    s.roll_rad = rng.Uniform(-o.max_roll_deg, o.max_roll_deg) * kDegToRad;
    s.yaw_rad = rng.Uniform(-o.max_yaw_deg, o.max_yaw_deg) * kDegToRad;
    s.pitch_rad = rng.Uniform(-o.max_pitch_deg, o.max_pitch_deg) * kDegToRad;
    for (int place = 0; place < 20 && !ok; ++place) {
      s.centre_u_px = rng.Uniform(0, s.width_px - 1);
      s.centre_v_px = rng.Uniform(0, s.height_px - 1);
      const GroundTruth t = ComputeGroundTruth(s);
      ok = t.plate_margin_px >= kPlateMarginPx && t.min_half_border_px >= o.min_half_border_px &&
           t.max_border_tilt_rad <= o.max_border_tilt_deg * kDegToRad;
    }
  }
  if (!ok) {  // not reached with sane options: a plain frontal benchmark
    s.checker_width_px = std::max(o.min_width_px, 2.5 * o.min_half_border_px);
    s.roll_rad = s.yaw_rad = s.pitch_rad = 0;
    s.centre_u_px = 0.5 * (s.width_px - 1);
    s.centre_v_px = 0.5 * (s.height_px - 1);
  }
  Degradations(rng, s);
  return s;
}

std::vector<SceneSpec> MakeCorpus(const CorpusOptions& o) {
  Random master(o.seed);
  std::vector<SceneSpec> specs;
  specs.reserve(static_cast<std::size_t>(std::max(0, o.positives) + std::max(0, o.negatives) +
                                         std::max(0, o.decoys)));
  for (int i = 0; i < o.positives; ++i) {
    SceneSpec s = MakeFairPositive(o, master.Next());
    s.background = i % kNumBackgrounds;  // every style equally often
    specs.push_back(s);
  }
  for (int i = 0; i < o.negatives; ++i) {
    Random rng(master.Next());
    SceneSpec s;
    FrameSize(o, rng, s);
    s.with_benchmark = false;
    Degradations(rng, s);
    s.background = i % kNumBackgrounds;
    s.num_distractors = rng.Int(2, 8);  // the colours are there, the pattern is not
    specs.push_back(s);
  }
  for (int i = 0; i < o.decoys; ++i) {
    SceneSpec s = MakeFairPositive(o, master.Next());
    s.decoy = static_cast<Decoy>(1 + i % kNumDecoyKinds);
    s.background = (i / kNumDecoyKinds) % kNumBackgrounds;
    specs.push_back(s);
  }
  return specs;
}

}  // namespace mdock::synth
