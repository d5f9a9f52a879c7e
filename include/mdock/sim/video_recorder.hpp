// A video of a simulated run: the child's camera image beside the top-down view, with an
// optional caption strip below, written with OpenCV's FFmpeg backend.
//
// The container and codec follow the file's extension (checked on Debian 12, OpenCV 4.6):
//   .mp4  H.264 ('avc1'), falling back to MPEG-4 part 2 ('mp4v') where no H.264 encoder is
//         built in
//   .avi  Motion JPEG ('MJPG')
// Any other extension is refused.
#pragma once

#include <string>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace mdock::sim {

// The frame size that holds camera and top-down side by side at the camera's height (the
// top-down view scaled to it), plus a caption strip, rounded up to even sides (H.264
// with 4:2:0 chroma needs them).
cv::Size SideBySideFrameSize(cv::Size camera_px, cv::Size topdown_px, int caption_strip_px = 0);

// Composes one video frame of frame_px: both images scaled to a common height (the frame's
// height less the caption strip), left and right, centred horizontally on a black canvas;
// the caption, if not empty, written in the strip below. Grey images are accepted.
cv::Mat ComposeSideBySide(const cv::Mat& camera_bgr, const cv::Mat& topdown_bgr, cv::Size frame_px,
                          int caption_strip_px = 0, const std::string& caption = {});

class VideoRecorder {
 public:
  VideoRecorder() = default;
  ~VideoRecorder();
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  // Opens path for frames of frame_px at fps, replacing an existing file. On failure
  // returns false and error() is one line naming the file and the reason (unknown
  // extension, missing or unwritable directory, codec not available, bad size or rate).
  // caption_strip_px reserves a strip at the bottom of each frame for Write's caption.
  bool Open(const std::string& path, double fps, cv::Size frame_px, int caption_strip_px = 0);

  // Writes one frame composed by ComposeSideBySide (an empty image leaves its side black).
  // Returns false (with error()) when the recorder is not open or both images are empty.
  bool Write(const cv::Mat& camera_bgr, const cv::Mat& topdown_bgr,
             const std::string& caption = {});

  // Finishes the file; Open may be called again afterwards. Also done by the destructor.
  void Close();

  bool is_open() const { return writer_.isOpened(); }
  const std::string& error() const { return error_; }
  const std::string& path() const { return path_; }
  // The FourCC actually used, e.g. "avc1", empty before Open.
  const std::string& codec() const { return codec_; }
  int frames_written() const { return frames_written_; }
  cv::Size frame_size() const { return frame_px_; }

 private:
  cv::VideoWriter writer_;
  std::string path_;
  std::string codec_;
  std::string error_;
  cv::Size frame_px_;
  int caption_strip_px_ = 0;
  int frames_written_ = 0;
};

}  // namespace mdock::sim
