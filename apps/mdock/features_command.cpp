// mdock features: the image features (uh, kh, su) of every image or video frame given.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "commands.hpp"
#include "config_option.hpp"
#include "mdock/camera/raw_frame_file.hpp"
#include "mdock/control/features.hpp"
#include "mdock/io/cv_image_view.hpp"
#include "mdock/io/image_source.hpp"
#include "mdock/io/overlay.hpp"
#include "mdock/util/angles.hpp"
#include "mdock/vision/detector.hpp"
#include "mdock/vision/frame_spec.hpp"
#include "out_dir.hpp"

namespace mdock::app {

namespace {

struct FeaturesOptions {
  std::vector<std::string> paths;
  std::string frames_path, frame_format = "yuyv";  // a file of raw frames
  std::string raw_spec;                            // FORMAT:WxH: each PATH is one raw frame of it
  std::string config_path;
  std::string overlay_dir;
  std::string impl = "fast";
  bool json = false;
  bool track = false;
};

// features: what the child acts on (kh corrected for the camera's roll).
nlohmann::ordered_json ToJson(const io::FrameRef& f, const vision::Detection& d,
                              const control::Features& features) {
  nlohmann::ordered_json j;
  j["file"] = f.file;
  j["frame"] = f.frame;
  j["found"] = d.found();
  if (d.found()) {
    j["uh"] = d.uh_px;
    j["vh"] = d.vh_px;
    j["kh"] = d.kh;
    j["su"] = d.su_px;
    j["kh_corrected"] = features.kh;
  } else {
    j["uh"] = nullptr;
    j["vh"] = nullptr;
    j["kh"] = nullptr;
    j["su"] = nullptr;
    j["kh_corrected"] = nullptr;
  }
  j["ng"] = d.ng;
  j["status"] = vision::ToString(d.status);
  j["groups"] = d.num_groups;
  j["border_left"] = d.border_left;
  j["border_right"] = d.border_right;
  j["fit_rms_px"] = d.fit_rms_px;
  j["su_subpixel"] = d.su_subpixel;
  j["check_offset_px"] = d.check_offset_px;
  j["second_look"] = d.second_look;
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

// One frame: detect, print, and draw its overlay; false when the overlay cannot be written.
class FrameProcessor {
 public:
  FrameProcessor(const FeaturesOptions& opt, const config::SystemConfig& cfg)
      : opt_(opt),
        cfg_(cfg),
        camera_(cfg.intrinsics()),
        tilt_rad_(cfg.camera.tilt_deg * util::kRadPerDeg),
        detector_(cfg.detector, opt.impl == "reference" ? vision::DetectorImpl::kReference
                                                        : vision::DetectorImpl::kFast) {}

  // The table's header (not with --json).
  void PrintHeader() const {
    if (opt_.json) return;
    std::printf("%-32s %5s %5s %8s %8s %9s %6s %4s  %s\n", "file", "frame", "found", "uh", "vh",
                "kh", "su", "NG", "status");
  }

  bool Process(const io::FrameRef& f, const vision::ImageView& view) {
    if (f.file != previous_file_) previous_ = vision::Detection{};  // a new sequence
    previous_file_ = f.file;
    const vision::Detection d =
        opt_.track ? detector_.DetectTracked(view, previous_) : detector_.Detect(view);
    previous_ = d;
    if (opt_.json) {
      std::printf(
          "%s\n",
          ToJson(f, d, control::FeaturesFromDetection(d, camera_, tilt_rad_)).dump().c_str());
    } else if (d.found()) {
      std::printf("%-32s %5d %5s %8.2f %8.2f %9.5f %6.2f %4d  %s\n", f.file.c_str(), f.frame, "yes",
                  d.uh_px, d.vh_px, d.kh, d.su_px, d.ng, vision::ToString(d.status));
    } else {
      std::printf("%-32s %5d %5s %8s %8s %9s %6s %4d  %s\n", f.file.c_str(), f.frame, "no", "-",
                  "-", "-", "-", d.ng, vision::ToString(d.status));
    }
    std::fflush(stdout);
    return opt_.overlay_dir.empty() ||
           WriteOverlay(f, f.bgr.empty() ? io::BgrMatOfView(view) : f.bgr, d);
  }

 private:
  bool WriteOverlay(const io::FrameRef& f, const cv::Mat& bgr, const vision::Detection& d) {
    const cv::Mat overlay = io::DrawDetectionOverlay(
        bgr, d, detector_.chosen_group(), detector_.border_points(), cfg_.detector.check_offset_px);
    const bool sequence = io::IsVideoPath(f.file) || !opt_.frames_path.empty();
    const std::string out =
        (std::filesystem::path(opt_.overlay_dir) / OverlayName(f, sequence)).string();
    bool written = false;
    try {
      written = cv::imwrite(out, overlay);
    } catch (const cv::Exception&) {
    }
    if (!written) std::cerr << "mdock features: " << out << ": cannot write the overlay\n";
    return written;
  }

  const FeaturesOptions& opt_;
  const config::SystemConfig& cfg_;
  geometry::CameraIntrinsics camera_;
  double tilt_rad_;
  vision::Detector detector_;
  vision::Detection previous_;
  std::string previous_file_;
};

// A file of raw frames of the configuration's camera size, frame by frame.
// The exit code: 2 when the file cannot be read as frames of the camera's size (bad input),
// 1 when an overlay could not be written.
int ForEachRawFrame(
    const FeaturesOptions& opt, const config::SystemConfig& cfg,
    const std::function<void()>& on_open,
    const std::function<bool(const io::FrameRef&, const vision::ImageView&)>& on_frame) {
  vision::PixelFormat format = vision::PixelFormat::kYuyv;
  vision::PixelFormatFromString(opt.frame_format.c_str(), &format);
  try {
    camera::RawFrameReader reader(opt.frames_path,
                                  {cfg.camera.width_px, cfg.camera.height_px, format});
    on_open();
    std::vector<std::uint8_t> bytes;
    vision::ImageView view;
    bool ok = true;
    io::FrameRef ref;
    ref.file = opt.frames_path;
    for (; reader.Next(bytes, &view); ++ref.frame) ok = on_frame(ref, view) && ok;
    return ok ? 0 : 1;
  } catch (const std::runtime_error& e) {
    std::cerr << "mdock features: --frames " << e.what() << "\n";
    return 2;
  }
}

// Each path one raw frame of the --raw size and format (what a board's camera delivers,
// and what the Cortex-M7 firmware reads): 2 on the first file that is not such a frame.
int ForEachRawFile(const FeaturesOptions& opt, FrameProcessor& processor) {
  vision::FrameSpec spec;
  const std::string problem = vision::ParseFrameSpec(opt.raw_spec.c_str(), &spec);
  if (!problem.empty()) {
    std::cerr << "mdock features: --raw: " << problem << "\n";
    return 2;
  }
  processor.PrintHeader();
  bool ok = true;
  std::vector<std::uint8_t> bytes(spec.FrameBytes());
  for (const std::string& path : opt.paths) {
    std::ifstream in(path, std::ios::binary);
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (!in || ec || !std::filesystem::is_regular_file(path)) {
      std::cerr << "mdock features: " << path << ": cannot open\n";
      return 2;
    }
    if (size != spec.FrameBytes()) {
      std::cerr << "mdock features: " << path << ": " << size << " bytes, a " << opt.raw_spec
                << " frame is " << spec.FrameBytes() << "\n";
      return 2;
    }
    if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size))) {
      std::cerr << "mdock features: " << path << ": read error\n";
      return 2;
    }
    io::FrameRef ref;
    ref.file = path;
    ok = processor.Process(ref, vision::ImageView::Packed(bytes.data(), spec.width_px,
                                                          spec.height_px, spec.format)) &&
         ok;
  }
  return ok ? 0 : 1;
}

int Run(const FeaturesOptions& opt) {
  const auto loaded = LoadConfigOrReport(opt.config_path, "features");
  if (!loaded) return 2;
  const config::SystemConfig* cfg = &loaded->system;
  if (opt.paths.empty() == opt.frames_path.empty()) {
    std::cerr << "mdock features: give PATH... or --frames FILE\n";
    return 2;
  }
  if (!PrepareOutDir(opt.overlay_dir, "mdock features", "--overlay")) return 2;
  FrameProcessor processor(opt, *cfg);
  if (!opt.raw_spec.empty()) {
    if (!opt.frames_path.empty()) {
      std::cerr << "mdock features: give --raw FORMAT:WxH FILE... or --frames FILE, not both\n";
      return 2;
    }
    return ForEachRawFile(opt, processor);
  }
  if (!opt.frames_path.empty()) {
    return ForEachRawFrame(
        opt, *cfg, [&] { processor.PrintHeader(); },
        [&](const io::FrameRef& f, const vision::ImageView& view) {
          return processor.Process(f, view);
        });
  }
  processor.PrintHeader();
  bool overlays_ok = true;
  const bool ok = io::ForEachFrame(opt.paths, [&](const io::FrameRef& f) {
    if (!f.error.empty()) {
      std::cerr << "mdock features: " << f.error << "\n";
      return;
    }
    overlays_ok = processor.Process(f, io::ViewOfBgrMat(f.bgr)) && overlays_ok;
  });
  return ok && overlays_ok ? 0 : 1;
}

}  // namespace

void AddFeaturesCommand(CLI::App& app, int& exit_code) {
  auto opt = std::make_shared<FeaturesOptions>();
  auto* cmd = app.add_subcommand(
      "features", "Extract the benchmark's image features (uh, kh, su) from images or video");
  cmd->add_option("PATH", opt->paths,
                  "Image files (PNG, JPEG, BMP, PPM), directories of them, or video files");
  cmd->add_option("--frames", opt->frames_path,
                  "Or a file of raw frames of the configuration's camera size, one after another "
                  "(as mdock-child --frames "
                  "plays them)");
  cmd->add_option("--frame-format", opt->frame_format,
                  "Pixel format of --frames: yuyv, rgb565, rgb888, bgr888")
      ->check(CLI::IsMember({"yuyv", "rgb565", "rgb888", "bgr888"}));
  cmd->add_option("--raw", opt->raw_spec,
                  "Each PATH is one raw frame of this format and size, FORMAT:WxH (rgb565 "
                  "little-endian, yuyv, rgb888, bgr888; packed rows), e.g. rgb565:640x480: what "
                  "the Cortex-M7 firmware reads");
  cmd->add_flag("--json", opt->json, "One JSON object per image or frame (JSON Lines)");
  cmd->add_option("--overlay", opt->overlay_dir,
                  "Write each frame with the chosen group, border points and fitted line drawn");
  cmd->add_option("--config", opt->config_path,
                  "YAML configuration (default: Table 1 of the paper)");
  cmd->add_flag("--track", opt->track,
                "Search a window around the previous frame's detection first");
  cmd->add_option("--impl", opt->impl, "Detector implementation")
      ->check(CLI::IsMember({"fast", "reference"}));
  cmd->callback([opt, &exit_code] { exit_code = Run(*opt); });
}

}  // namespace mdock::app
