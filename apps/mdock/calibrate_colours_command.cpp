// mdock calibrate colours: the colour model (detector.colours: paints) fitted to the red and
// green of a user's own benchmark, from images in which it is found, or to the real-world
// corpus's paints and light (--real-world: how the built-in default was made).
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "config_option.hpp"
#include "data_path.hpp"
#include "mdock/io/image_source.hpp"
#include "mdock/synth/real_world.hpp"
#include "mdock/vision/colour_calibration.hpp"
#include "mdock/vision/detector.hpp"
#include "option_checks.hpp"

namespace mdock::app {

namespace {

struct ColoursOptions {
  std::vector<std::string> images;
  std::string config;  // the detector's other parameters (and the search's model)
  std::string out;
  bool real_world = false;
  int frames = 600;
  std::uint64_t seed = 7;
  std::string paints = RealWorldDataPath("paints.csv");
  std::string backgrounds = RealWorldDataPath("backgrounds.csv");
  vision::ColourFitOptions fit;
};

vision::ImageView BgrView(const cv::Mat& bgr) {
  return vision::ImageView::Packed(bgr.data, bgr.cols, bgr.rows, vision::PixelFormat::kBgr888);
}

// The search that finds the user's benchmark before its colours are known: the
// detector's geometric checks with a loose colour model, so that a dark, pale or bluish
// paint still makes a benchmark; its detection must pass every check the detector makes.
vision::DetectorParams SearchParams(vision::DetectorParams p) {
  p.colours = "paints";
  p.red_over_green = p.red_over_blue = p.green_over_red = p.green_over_blue = 1.125;
  p.red_min_intensity = p.green_min_intensity = 16;
  return p;
}

std::string Percent(double f) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f %%", 100.0 * f);
  return buf;
}

std::string FormatModel(const vision::ColourFit& fit, const std::string& source) {
  const vision::ColourRule& r = fit.rule;
  auto ratio = [](int q5) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.5g", q5 / 32.0);
    return std::string(buf);
  };
  std::string s;
  s += "# mdock calibrate colours: " + source + "\n";
  s += "# classified: red blocks " + Percent(fit.red_coverage) + ", green blocks " +
       Percent(fit.green_coverage) + ", plate " + Percent(fit.plate_classified) + "\n";
  s += "# each ratio set by: margin (midway between the plate's colour and the blocks'), "
       "plate (the plate's own colour under the light) or floor (the least ratio allowed)\n";
  s += "detector:\n";
  s += "  colours: paints\n";
  s += "  red_over_green: " + ratio(r.red_over_green_q5) + "    # " + fit.red_over_green_by + "\n";
  s += "  red_over_blue: " + ratio(r.red_over_blue_q5) + "     # " + fit.red_over_blue_by + "\n";
  s += "  green_over_red: " + ratio(r.green_over_red_q5) + "    # " + fit.green_over_red_by + "\n";
  s +=
      "  green_over_blue: " + ratio(r.green_over_blue_q5) + "   # " + fit.green_over_blue_by + "\n";
  s += "  red_min_intensity: " + std::to_string(r.red_min) + "\n";
  s += "  green_min_intensity: " + std::to_string(r.green_min) + "\n";
  return s;
}

int Run(const ColoursOptions& o) {
  if (o.real_world == !o.images.empty()) {
    std::cerr << "mdock calibrate colours: give IMAGES or --real-world (one of the two)\n";
    return 2;
  }
  const std::vector<std::string> bad = o.fit.Validate();
  if (!bad.empty()) {
    std::string m;
    for (const std::string& b : bad) m += (m.empty() ? "" : "; ") + b;
    std::cerr << "mdock calibrate colours: " << m << "\n";
    return 2;
  }
  vision::ColourSamples samples;
  std::string source;
  if (o.real_world) {
    synth::RealWorldLibrary library;
    if (!LoadRealWorldLibraryOrReport(o.paints, o.backgrounds, "calibrate colours", &library)) {
      return 2;
    }
    synth::RealWorldOptions ro;
    ro.positives = o.frames;
    ro.negatives = 0;
    ro.decoys = 0;
    ro.seed = o.seed;
    ro.reference_fraction = 0.0;  // the real paints only
    const vision::DetectorParams params;
    for (const synth::RealWorldSpec& spec : synth::MakeRealWorldCorpus(ro, library)) {
      const synth::SyntheticFrame f = synth::RenderRealWorld(spec, library);
      vision::PlateToImage plate;
      for (int i = 0; i < 9; ++i) plate.h[i] = f.truth.plate_to_image(i / 3, i % 3);
      const vision::WhiteBalance wb =
          params.white_balance
              ? vision::EstimateWhiteBalance(BgrView(f.bgr), params.white_balance_step_px,
                                             params.white_balance_max_gain)
              : vision::WhiteBalance{};
      vision::SampleBenchmarkColours(BgrView(f.bgr), plate, wb, &samples);
    }
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%d real-world corpus frames (seed %llu; %zu reds, %zu greens, %zu photos), "
                  "sampled where the ground truth puts the blocks and the plate",
                  o.frames, static_cast<unsigned long long>(o.seed), library.reds.size() - 1,
                  library.greens.size() - 1, library.photos.size());
    source = buf;
  } else {
    const auto cfg = LoadConfigOrReport(o.config, "calibrate colours");
    if (!cfg) return 2;
    vision::Detector search(SearchParams(cfg->system.detector), vision::DetectorImpl::kFast);
    int found = 0, frames = 0;
    const bool ok = io::ForEachFrame(o.images, [&](const io::FrameRef& f) {
      if (!f.error.empty()) {
        std::cerr << "mdock calibrate colours: " << f.error << "\n";
        return;
      }
      ++frames;
      const vision::Detection d = search.Detect(BgrView(f.bgr));
      if (!d.found()) {
        std::cerr << "mdock calibrate colours: " << f.file << (f.frame ? ":" : "")
                  << (f.frame ? std::to_string(f.frame) : "") << ": benchmark not found ("
                  << vision::ToString(d.status) << "), skipped\n";
        return;
      }
      ++found;
      vision::WhiteBalance wb;  // what the search corrected by, as the detector will
      wb.gain_r = d.white_balance_r;
      wb.gain_b = d.white_balance_b;
      vision::SampleBenchmarkColours(
          BgrView(f.bgr), vision::PlateFromDetection(d.uh_px, d.vh_px, d.su_px, d.kh, d.kv), wb,
          &samples);
    });
    if (!ok) return 2;
    if (found == 0) {
      std::cerr << "mdock calibrate colours: the benchmark was found in none of the " << frames
                << " frames; nothing to fit\n";
      return 1;
    }
    source = std::to_string(found) + " of " + std::to_string(frames) +
             " frames in which the benchmark was found";
  }
  vision::ColourFit fit;
  try {
    fit = vision::FitColourRule(samples, o.fit);
  } catch (const std::exception& e) {
    std::cerr << "mdock calibrate colours: " << e.what() << "\n";
    return 1;
  }
  source += "; " + std::to_string(samples.red.size()) + " red, " +
            std::to_string(samples.green.size()) + " green and " +
            std::to_string(samples.plate.size()) + " plate samples";
  const std::string text = FormatModel(fit, source);
  if (o.out.empty()) {
    std::fputs(text.c_str(), stdout);
    return 0;
  }
  std::ofstream out(o.out);
  if (!(out << text)) {
    std::cerr << "mdock calibrate colours: " << o.out << ": cannot write\n";
    return 2;
  }
  std::fputs(text.c_str(), stdout);
  return 0;
}

}  // namespace

CLI::App* AddCalibrateColoursCommand(CLI::App& calibrate, int& exit_code) {
  auto o = std::make_shared<ColoursOptions>();
  auto* cmd = calibrate.add_subcommand(
      "colours",
      "Fit the detector's colour model (detector.colours: paints) to your benchmark's red and "
      "green: from images in which it is found, or to the real-world corpus (--real-world)");
  cmd->add_option("images", o->images, "Images, directories of them or videos of your benchmark");
  cmd->add_option("--config", o->config, "The detector's other parameters (YAML)");
  cmd->add_option("--out", o->out, "Write the model here as a YAML detector section");
  cmd->add_flag("--real-world", o->real_world,
                "Fit to the real-world corpus's paints, photos and light (the built-in default)");
  cmd->add_option("--frames", o->frames, "--real-world: frames rendered")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", o->seed, "--real-world: seed of the frames")->check(SeedCheck());
  cmd->add_option("--coverage", o->fit.coverage,
                  "Fraction of each block's pixels to classify, at least")
      ->check(CLI::Range(0.5, 1.0));
  cmd->add_option("--min-ratio", o->fit.min_ratio, "No ratio below this")
      ->check(CLI::Range(1.0, 4.0));
  cmd->add_option("--plate-pass", o->fit.plate_pass,
                  "Fraction of plate pixels each ratio may let through, at most")
      ->check(CLI::Range(0.0, 0.5));
  cmd->add_option("--paints", o->paints, "--real-world: the paint table (CSV)");
  cmd->add_option("--backgrounds", o->backgrounds, "--real-world: the photo list (CSV)");
  cmd->callback([o, &exit_code] { exit_code = Run(*o); });
  return cmd;
}

}  // namespace mdock::app
