// Frames from image files, directories of them and video files, with every way a file can
// be bad reported as one line naming the file.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace mdock::io {

// Limits on decoded frames: larger ones are rejected as absurd before decoding.
inline constexpr int kMaxFrameSidePx = 16384;
inline constexpr long long kMaxFramePixels = 64LL * 1024 * 1024;

// Makes OpenCV's own decoders refuse frames beyond the limits above and keeps its log
// quiet; call once at start-up, before any decoding.
void ConfigureOpenCvDecoding();

struct LoadedImage {
  cv::Mat bgr;        // CV_8UC3, empty on error
  std::string error;  // one line, empty on success
};

// Reads PNG, JPEG, BMP or PPM/PGM. Checks the file exists and is not empty, that PNG and
// JPEG files are complete (IEND, EOI), the size from the header, then decodes.
LoadedImage LoadImageFile(const std::string& path);
// The same checks and decoding on a file's bytes already read; `path` names it in errors.
LoadedImage DecodeImageBytes(const std::vector<std::uint8_t>& bytes, const std::string& path);

bool IsImagePath(const std::string& path);
bool IsVideoPath(const std::string& path);

struct FrameRef {
  std::string file;
  int frame = 0;  // frame index within a video, 0 for images
  cv::Mat bgr;    // empty when error is set
  std::string error;
};

// Expands PATH arguments (files, directories sorted by name, videos frame by frame) and
// calls on_frame for each frame or for each error, in order. Returns false if any path
// had an error.
bool ForEachFrame(const std::vector<std::string>& paths,
                  const std::function<void(const FrameRef&)>& on_frame);

}  // namespace mdock::io
