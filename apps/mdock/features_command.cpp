// mdock features: the image features (uh, kh, su) of every image or video frame given.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "commands.hpp"
#include "config_option.hpp"
#include "mdock/io/cv_image_view.hpp"
#include "mdock/io/image_source.hpp"
#include "mdock/io/overlay.hpp"
#include "mdock/vision/detector.hpp"

namespace mdock::app {

namespace {

struct FeaturesOptions {
  std::vector<std::string> paths;
  std::string config_path;
  std::string overlay_dir;
  std::string impl = "fast";
  bool json = false;
  bool track = false;
};

nlohmann::ordered_json ToJson(const io::FrameRef& f, const vision::Detection& d) {
  nlohmann::ordered_json j;
  j["file"] = f.file;
  j["frame"] = f.frame;
  j["found"] = d.found();
  if (d.found()) {
    j["uh"] = d.uh_px;
    j["vh"] = d.vh_px;
    j["kh"] = d.kh;
    j["su"] = d.su_px;
  } else {
    j["uh"] = nullptr;
    j["vh"] = nullptr;
    j["kh"] = nullptr;
    j["su"] = nullptr;
  }
  j["ng"] = d.ng;
  j["status"] = vision::ToString(d.status);
  j["groups"] = d.num_groups;
  j["border_left"] = d.border_left;
  j["border_right"] = d.border_right;
  j["fit_rms_px"] = d.fit_rms_px;
  j["tracked"] = d.tracked;
  j["time_us"] = d.time_us;
  return j;
}

std::string OverlayName(const io::FrameRef& f, bool is_video) {
  const std::string stem = std::filesystem::path(f.file).stem().string();
  if (!is_video) return stem + "_overlay.png";
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, "_f%05d_overlay.png", f.frame);
  return stem + suffix;
}

int Run(const FeaturesOptions& opt) {
  const auto cfg = LoadConfigOrReport(opt.config_path, "features");
  if (!cfg) return 2;
  if (!opt.overlay_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(opt.overlay_dir, ec);
    if (ec) {
      std::cerr << "mdock features: " << opt.overlay_dir << ": cannot create the overlay directory ("
                << ec.message() << ")\n";
      return 2;
    }
  }
  vision::Detector detector(cfg->detector, opt.impl == "reference" ? vision::DetectorImpl::kReference
                                                                   : vision::DetectorImpl::kFast);
  if (!opt.json) {
    std::printf("%-32s %5s %5s %8s %8s %9s %5s %4s  %s\n", "file", "frame", "found", "uh", "vh",
                "kh", "su", "NG", "status");
  }
  vision::Detection previous;
  std::string previous_file;
  bool overlay_ok = true;
  const bool ok = io::ForEachFrame(opt.paths, [&](const io::FrameRef& f) {
    if (!f.error.empty()) {
      std::cerr << "mdock features: " << f.error << "\n";
      return;
    }
    if (f.file != previous_file) previous = vision::Detection{};  // a new sequence
    previous_file = f.file;
    const vision::ImageView view = io::ViewOfBgrMat(f.bgr);
    const vision::Detection d =
        opt.track ? detector.DetectTracked(view, previous) : detector.Detect(view);
    previous = d;
    if (opt.json) {
      std::printf("%s\n", ToJson(f, d).dump().c_str());
    } else if (d.found()) {
      std::printf("%-32s %5d %5s %8.2f %8.2f %9.5f %5d %4d  %s\n", f.file.c_str(), f.frame, "yes",
                  d.uh_px, d.vh_px, d.kh, d.su_px, d.ng, vision::ToString(d.status));
    } else {
      std::printf("%-32s %5d %5s %8s %8s %9s %5s %4d  %s\n", f.file.c_str(), f.frame, "no", "-",
                  "-", "-", "-", d.ng, vision::ToString(d.status));
    }
    if (!opt.overlay_dir.empty()) {
      const cv::Mat overlay = io::DrawDetectionOverlay(f.bgr, d, detector.chosen_group(),
                                                       detector.border_points(),
                                                       cfg->detector.check_offset_px);
      const std::string out = (std::filesystem::path(opt.overlay_dir) /
                               OverlayName(f, io::IsVideoPath(f.file))).string();
      bool written = false;
      try {
        written = cv::imwrite(out, overlay);
      } catch (const cv::Exception&) {
      }
      if (!written) {
        std::cerr << "mdock features: " << out << ": cannot write the overlay\n";
        overlay_ok = false;
      }
    }
    std::fflush(stdout);
  });
  return ok && overlay_ok ? 0 : 1;
}

}  // namespace

void AddFeaturesCommand(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<FeaturesOptions>();
  auto* cmd = app.add_subcommand(
      "features", "Extract the benchmark's image features (uh, kh, su) from images or video");
  cmd->add_option("PATH", opt->paths,
                  "Image files (PNG, JPEG, BMP, PPM), directories of them, or video files")
      ->required();
  cmd->add_flag("--json", opt->json, "One JSON object per image or frame (JSON Lines)");
  cmd->add_option("--overlay", opt->overlay_dir,
                  "Write each frame with the chosen group, border points and fitted line drawn");
  cmd->add_option("--config", opt->config_path, "YAML configuration (default: Table 1 of the paper)");
  cmd->add_flag("--track", opt->track,
                "Search a window around the previous frame's detection first");
  cmd->add_option("--impl", opt->impl, "Detector implementation")
      ->check(CLI::IsMember({"fast", "reference"}));
  cmd->callback([opt, &exit_code] { exit_code = Run(*opt); });
}

}  // namespace mdock::app
