// mdock accuracy: the detector's accuracy on a seeded corpus with exact ground truth, as
// tables by colour, border tilt and width, with false positives on negatives and decoys.
// --real-world: the benchmark in real paints' colours pasted into real photographs under a
// camera model (mdock/synth/real_world.hpp, issue #13); otherwise the synthetic corpus of
// `mdock synth` and the accuracy test.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "commands.hpp"
#include "config_option.hpp"
#include "data_path.hpp"
#include "mdock/synth/accuracy_report.hpp"
#include "mdock/synth/benchmark_scene.hpp"
#include "mdock/synth/real_world.hpp"
#include "mdock/vision/detector.hpp"
#include "option_checks.hpp"

namespace mdock::app {

namespace {

struct AccuracyOptions {
  bool real_world = false;
  int positives = 2000, negatives = 330, decoys = 100;
  std::uint64_t seed = 2026;
  double min_width_px = 10, max_roll_deg = 45, max_border_tilt_deg = 45;
  std::string paints = RealWorldDataPath("paints.csv");
  std::string backgrounds = RealWorldDataPath("backgrounds.csv");
  std::string config;       // the detector's parameters (default: the built-in ones)
  std::string out_dir;      // accuracy.txt and frames.csv
  std::string save_misses;  // PNGs of missed positives and false positives
};

vision::ImageView BgrView(const cv::Mat& bgr) {
  return vision::ImageView::Packed(bgr.data, bgr.cols, bgr.rows, vision::PixelFormat::kBgr888);
}

// Every field but the wall time.
bool SameDetection(const vision::Detection& a, const vision::Detection& b) {
  return a.status == b.status && a.uh_px == b.uh_px && a.vh_px == b.vh_px && a.kh == b.kh &&
         a.su_px == b.su_px && a.ng == b.ng && a.num_candidates == b.num_candidates &&
         a.num_groups == b.num_groups && a.border_left == b.border_left &&
         a.border_right == b.border_right && a.fit_rms_px == b.fit_rms_px && a.kv == b.kv &&
         a.vertical_points == b.vertical_points && a.vertical_fit_rms_px == b.vertical_fit_rms_px &&
         a.kh_roll_corrected == b.kh_roll_corrected && a.capacity_exceeded == b.capacity_exceeded;
}

struct Detectors {
  explicit Detectors(const vision::DetectorParams& p)
      : fast(p, vision::DetectorImpl::kFast), reference(p, vision::DetectorImpl::kReference) {}
  vision::Detector fast;
  vision::Detector reference;
};

// What the title says of the detector's parameters.
std::string DescribeParams(const vision::DetectorParams& p, const std::string& config) {
  char buf[256];
  if (p.colours == "paper") {
    std::snprintf(buf, sizeof buf, "colours paper (ratio %g, min %d)", p.dominance_ratio,
                  p.min_intensity);
  } else {
    std::snprintf(buf, sizeof buf, "colours paints (R/G %g R/B %g G/R %g G/B %g, min %d/%d)",
                  p.red_over_green, p.red_over_blue, p.green_over_red, p.green_over_blue,
                  p.red_min_intensity, p.green_min_intensity);
  }
  std::string s = std::string(config.empty() ? "built-in DetectorParams" : config) + ": " + buf;
  s += p.rotated_check ? ", rotated check" : ", axis-aligned check only";
  s += ", offsets " + std::to_string(p.check_offset_px);
  for (int o = p.NextCheckOffsetPx(p.check_offset_px); o > 0; o = p.NextCheckOffsetPx(o)) {
    s += (p.NextCheckOffsetPx(o) == 0 ? " and " : ", ") + std::to_string(o);
  }
  if (p.second_look) {
    std::snprintf(buf, sizeof buf, ", second look (G/R %g G/B %g, min %d%s; plate contrast %g)",
                  p.second_look_green_over_red, p.second_look_green_over_blue,
                  p.second_look_green_min_intensity,
                  p.second_look_white_balance ? ", white-balanced" : "", p.min_plate_contrast);
    s += buf;
  }
  return s;
}

synth::FrameRecord Measure(Detectors& d, const synth::SyntheticFrame& f) {
  synth::FrameRecord r;
  r.kind = f.truth.present         ? synth::FrameKind::kPositive
           : f.spec.with_benchmark ? synth::FrameKind::kDecoy
                                   : synth::FrameKind::kNegative;
  r.decoy = f.spec.decoy;
  r.tilt_deg = f.truth.max_border_tilt_rad * 57.29577951308232;
  r.su_true_px = f.truth.su_px;
  r.uh_true_px = f.truth.uh_px;
  r.vh_true_px = f.truth.vh_px;
  const vision::Detection fast = d.fast.Detect(BgrView(f.bgr));
  const vision::Detection ref = d.reference.Detect(BgrView(f.bgr));
  r.fast = fast.status;
  r.reference = ref.status;
  r.same = SameDetection(fast, ref);
  r.uh_px = fast.uh_px;
  r.vh_px = fast.vh_px;
  r.su_px = fast.su_px;
  return r;
}

void SaveIfWrong(const std::string& dir, std::size_t index, const synth::FrameRecord& r,
                 const cv::Mat& bgr) {
  if (dir.empty()) return;
  const bool found = r.fast == vision::DetectStatus::kFound;
  const bool wrong = (r.kind == synth::FrameKind::kPositive) != found;
  if (!wrong) return;
  char name[64];
  std::snprintf(name, sizeof name, "%s_%05zu.png",
                r.kind == synth::FrameKind::kPositive ? "missed" : "false_positive", index);
  cv::imwrite((std::filesystem::path(dir) / name).string(), bgr);
}

void Progress(std::size_t done, std::size_t total) {
  if (done % 250 == 0 || done == total)
    std::fprintf(stderr, "mdock accuracy: %zu/%zu frames\n", done, total);
}

// The real-world corpus measured into `records`; its title, or nullopt when its library
// cannot be loaded (said on stderr).
std::optional<std::string> MeasureRealWorld(const AccuracyOptions& opt, Detectors& detectors,
                                            const std::string& described,
                                            std::vector<synth::FrameRecord>& records) {
  synth::RealWorldLibrary library;
  if (!LoadRealWorldLibraryOrReport(opt.paints, opt.backgrounds, "accuracy", &library)) {
    return std::nullopt;
  }
  synth::RealWorldOptions o;
  o.positives = opt.positives;
  o.negatives = opt.negatives;
  o.decoys = opt.decoys;
  o.seed = opt.seed;
  o.min_width_px = opt.min_width_px;
  o.min_su_px = opt.min_width_px;
  o.max_roll_deg = opt.max_roll_deg;
  o.max_border_tilt_deg = opt.max_border_tilt_deg;
  const std::vector<synth::RealWorldSpec> specs = synth::MakeRealWorldCorpus(o, library);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const synth::SyntheticFrame f = synth::RenderRealWorld(specs[i], library);
    synth::FrameRecord r = Measure(detectors, f);
    r.photo = std::filesystem::path(library.photos[specs[i].photo].path).stem().string();
    if (r.kind != synth::FrameKind::kNegative) {
      r.red = library.reds[specs[i].red].id;
      r.green = library.greens[specs[i].green].id;
    }
    r.light_unevenness = synth::LightUnevenness(specs[i]);
    r.cast = synth::WhiteBalanceCast(specs[i]);
    SaveIfWrong(opt.save_misses, i, r, f.bgr);
    records.push_back(r);
    Progress(i + 1, specs.size());
  }
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "real-world corpus, seed %llu: %d positives (su >= %g px, roll <= %g deg, border "
                "tilt <= %g deg), %d negatives, %d decoys; %zu photos, %zu reds, %zu greens "
                "(%s, %s); %s; fast (%s) and reference detectors",
                static_cast<unsigned long long>(opt.seed), opt.positives, opt.min_width_px,
                opt.max_roll_deg, opt.max_border_tilt_deg, opt.negatives, opt.decoys,
                library.photos.size(), library.reds.size(), library.greens.size(),
                opt.paints.c_str(), opt.backgrounds.c_str(), described.c_str(),
                vision::ToString(detectors.fast.simd_level()));
  return std::string(buf);
}

// The synthetic corpus (mdock synth's) measured into `records`; its title.
std::string MeasureSynthetic(const AccuracyOptions& opt, Detectors& detectors,
                             const std::string& described,
                             std::vector<synth::FrameRecord>& records) {
  synth::CorpusOptions o;
  o.positives = opt.positives;
  o.negatives = opt.negatives;
  o.decoys = opt.decoys;
  o.seed = opt.seed;
  o.max_border_tilt_deg = opt.max_border_tilt_deg;
  const std::vector<synth::SceneSpec> specs = synth::MakeCorpus(o);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const synth::SyntheticFrame f = synth::RenderScene(specs[i]);
    synth::FrameRecord r = Measure(detectors, f);
    r.photo = synth::ToString(static_cast<synth::Background>(
        ((specs[i].background % synth::kNumBackgrounds) + synth::kNumBackgrounds) %
        synth::kNumBackgrounds));
    if (r.kind != synth::FrameKind::kNegative) {
      r.red = "synth-printed";
      r.green = "synth-printed";
    }
    SaveIfWrong(opt.save_misses, i, r, f.bgr);
    records.push_back(r);
    Progress(i + 1, specs.size());
  }
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "synthetic corpus (mdock synth), seed %llu: %d positives (border tilt <= %g "
                "deg), %d negatives, %d decoys; %s; fast (%s) and reference detectors",
                static_cast<unsigned long long>(opt.seed), opt.positives, opt.max_border_tilt_deg,
                opt.negatives, opt.decoys, described.c_str(),
                vision::ToString(detectors.fast.simd_level()));
  return buf;
}

// accuracy.txt and frames.csv into `dir`; false after a line on stderr.
bool WriteOutputs(const std::string& dir_path, const std::string& tables,
                  const std::vector<synth::FrameRecord>& records) {
  const std::filesystem::path dir(dir_path);
  for (const auto& [name, text] :
       {std::pair<const char*, std::string>{"accuracy.txt", tables},
        std::pair<const char*, std::string>{"frames.csv", synth::FormatAccuracyCsv(records)}}) {
    const std::string path = (dir / name).string();
    std::ofstream out(path);
    if (!(out << text)) {
      std::cerr << "mdock accuracy: " << path << ": cannot write\n";
      return false;
    }
  }
  return true;
}

int Run(const AccuracyOptions& opt) {
  for (const std::string* dir : {&opt.out_dir, &opt.save_misses}) {
    if (dir->empty()) continue;
    std::error_code ec;
    std::filesystem::create_directories(*dir, ec);
    if (ec) {
      std::cerr << "mdock accuracy: " << *dir << ": cannot create the directory (" << ec.message()
                << ")\n";
      return 2;
    }
  }
  const auto cfg = LoadConfigOrReport(opt.config, "accuracy");
  if (!cfg) return 2;
  const vision::DetectorParams& params = cfg->system.detector;
  Detectors detectors(params);
  const std::string described = DescribeParams(params, opt.config);
  std::vector<synth::FrameRecord> records;
  std::string title;
  if (opt.real_world) {
    const std::optional<std::string> t = MeasureRealWorld(opt, detectors, described, records);
    if (!t) return 2;
    title = *t;
  } else {
    title = MeasureSynthetic(opt, detectors, described, records);
  }
  const std::string tables = synth::FormatAccuracyTables(records, title);
  std::fputs(tables.c_str(), stdout);
  if (!opt.out_dir.empty() && !WriteOutputs(opt.out_dir, tables, records)) return 2;
  return 0;
}

}  // namespace

void AddAccuracyCommand(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<AccuracyOptions>();
  auto* cmd = app.add_subcommand(
      "accuracy",
      "The detector's accuracy on a seeded corpus with ground truth: tables by colour, tilt "
      "and width, false positives on negatives and decoys");
  cmd->add_flag("--real-world", opt->real_world,
                "Real photographs as backgrounds, real paint colours, uneven light, white-balance "
                "error, shot and read noise (else the synthetic corpus of mdock synth)");
  cmd->add_option("--positives", opt->positives, "Frames with the benchmark")
      ->check(CLI::Range(0, 1000000));
  cmd->add_option("--negatives", opt->negatives, "Frames without it")
      ->check(CLI::Range(0, 1000000));
  cmd->add_option("--decoys", opt->decoys, "Frames with a red/green pattern that is not it")
      ->check(CLI::Range(0, 1000000));
  cmd->add_option("--seed", opt->seed, "Seed of the corpus")->check(SeedCheck());
  cmd->add_option("--min-width", opt->min_width_px,
                  "Real world: checker width and su at least this, px")
      ->check(FiniteInRange(4, 200));
  cmd->add_option("--max-roll", opt->max_roll_deg, "Real world: |roll| at most this, degrees")
      ->check(FiniteInRange(0, 90));
  cmd->add_option("--max-border-tilt", opt->max_border_tilt_deg,
                  "Positives whose imaged borders tilt at most this much, degrees")
      ->check(FiniteInRange(0, 90));
  cmd->add_option("--paints", opt->paints, "Real world: the paint table (CSV)");
  cmd->add_option("--backgrounds", opt->backgrounds, "Real world: the photo list (CSV)");
  cmd->add_option("--config", opt->config,
                  "The detector's parameters (a YAML file with a detector section, as `mdock "
                  "calibrate colours --out` writes; config/paper.yaml for the paper's rule)");
  cmd->add_option("--out", opt->out_dir, "Directory for accuracy.txt and frames.csv");
  cmd->add_option("--save-misses", opt->save_misses,
                  "Directory for PNGs of missed positives and false positives");
  cmd->callback([opt, &exit_code] { exit_code = Run(*opt); });
}

}  // namespace mdock::app
