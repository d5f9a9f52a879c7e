// mdock synth: writes synthetic camera frames of the benchmark with their ground truth, to
// try the detector (and your own) on frames whose answer is known.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <opencv2/imgcodecs.hpp>

#include "commands.hpp"
#include "mdock/synth/benchmark_scene.hpp"
#include "option_checks.hpp"

namespace mdock::app {

namespace {

struct SynthOptions {
  std::string out_dir;
  int positives = 8, negatives = 1, decoys = 1;
  std::uint64_t seed = 2024;
  double max_border_tilt_deg = 90;
  std::string format = "png";
};

// The frames an earlier corpus left in dir (frame_NNNN.png or .jpg, as Run names them),
// removed so that `features DIR` reads this corpus alone; how many, or -1 with *error.
int RemoveEarlierFrames(const std::filesystem::path& dir, std::string* error) {
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const bool ours =
        name.size() >= 14 && name.rfind("frame_", 0) == 0 &&
        name.find_first_not_of("0123456789", 6) == name.size() - 4 &&
        (name.substr(name.size() - 4) == ".png" || name.substr(name.size() - 4) == ".jpg");
    if (!ours || !entry.is_regular_file()) continue;
    if (!std::filesystem::remove(entry.path(), ec)) {
      *error = entry.path().string() + ": cannot remove (" + ec.message() + ")";
      return -1;
    }
    ++removed;
  }
  if (ec) {
    *error = dir.string() + ": cannot list (" + ec.message() + ")";
    return -1;
  }
  return removed;
}

int Run(const SynthOptions& opt) {
  std::error_code ec;
  std::filesystem::create_directories(opt.out_dir, ec);
  if (ec) {
    std::cerr << "mdock synth: " << opt.out_dir << ": cannot create the directory (" << ec.message()
              << ")\n";
    return 2;
  }
  std::string error;
  const int removed = RemoveEarlierFrames(opt.out_dir, &error);
  if (removed < 0) {
    std::cerr << "mdock synth: " << error << "\n";
    return 2;
  }
  if (removed > 0)
    std::printf("removed %d frames of an earlier corpus from %s\n", removed, opt.out_dir.c_str());
  synth::CorpusOptions corpus;
  corpus.positives = opt.positives;
  corpus.negatives = opt.negatives;
  corpus.decoys = opt.decoys;
  corpus.seed = opt.seed;
  corpus.max_border_tilt_deg = opt.max_border_tilt_deg;
  const std::vector<synth::SceneSpec> specs = synth::MakeCorpus(corpus);
  const std::string truth_path = (std::filesystem::path(opt.out_dir) / "truth.csv").string();
  std::ofstream truth(truth_path);
  if (!truth) {
    std::cerr << "mdock synth: " << truth_path << ": cannot write\n";
    return 2;
  }
  truth << "file,present,decoy,uh_px,vh_px,kh,su_px,seed\n";
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const synth::SyntheticFrame f = synth::RenderScene(specs[i]);
    char name[64];
    std::snprintf(name, sizeof name, "frame_%04zu.%s", i, opt.format.c_str());
    const std::string path = (std::filesystem::path(opt.out_dir) / name).string();
    std::vector<int> params;
    if (opt.format == "jpg") params = {cv::IMWRITE_JPEG_QUALITY, 92};
    if (!cv::imwrite(path, f.bgr, params)) {
      std::cerr << "mdock synth: " << path << ": cannot write\n";
      return 2;
    }
    char row[256];
    std::snprintf(row, sizeof row, "%s,%d,%s,%.4f,%.4f,%.6f,%.2f,%llu\n", name,
                  f.truth.present ? 1 : 0, synth::ToString(specs[i].decoy), f.truth.uh_px,
                  f.truth.vh_px, f.truth.kh, f.truth.su_px,
                  static_cast<unsigned long long>(specs[i].seed));
    truth << row;
  }
  std::printf("wrote %zu frames and truth.csv to %s (seed %llu)\n", specs.size(),
              opt.out_dir.c_str(), static_cast<unsigned long long>(opt.seed));
  return 0;
}

}  // namespace

void AddSynthCommand(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<SynthOptions>();
  auto* cmd =
      app.add_subcommand("synth", "Write synthetic benchmark frames with ground truth (truth.csv)");
  cmd->add_option("--out", opt->out_dir, "Output directory")->required();
  cmd->add_option("--positives", opt->positives, "Frames with the benchmark")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--negatives", opt->negatives, "Frames without it")->check(CLI::Range(0, 100000));
  cmd->add_option("--decoys", opt->decoys, "Frames with a red/green pattern that is not it")
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--seed", opt->seed, "Seed of the corpus")->check(SeedCheck());
  cmd->add_option("--max-border-tilt", opt->max_border_tilt_deg,
                  "Positives whose imaged borders tilt at most this much, degrees (90: any); "
                  "the accuracy test's corpus: --positives 320 --negatives 40 --decoys 60 "
                  "--max-border-tilt 20 (seed 2024)")
      ->check(CLI::Range(0.0, 90.0));
  cmd->add_option("--format", opt->format, "Image format")
      ->check(CLI::IsMember({"png", "jpg", "bmp", "ppm"}));
  cmd->callback([opt, &exit_code] { exit_code = Run(*opt); });
}

}  // namespace mdock::app
