#include "replay.hpp"

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "board.hpp"
#include "frame_file.hpp"
#include "mdock/robot/child_replay.hpp"
#include "mdock/robot/child_robot.hpp"
#include "mdock/vision/streaming_detector.hpp"
#include "semihosting.hpp"

namespace mdock::firmware {

namespace {

// Lines of a host file, read through semihosting into a fixed buffer.
class LineReader {
 public:
  LineReader(const char* path) : path_(path), handle_(semihosting::OpenRead(path)) {
    if (handle_ < 0) FailAt(path, "cannot open");
  }
  ~LineReader() { semihosting::Close(handle_); }
  // The next line, NUL-terminated (without its newline); null at the end.
  const char* Next() {
    for (;;) {
      char* newline = static_cast<char*>(std::memchr(buf_ + begin_, '\n', end_ - begin_));
      if (newline != nullptr) {
        *newline = '\0';
        const char* line = buf_ + begin_;
        begin_ = static_cast<std::size_t>(newline - buf_) + 1;
        return line;
      }
      if (begin_ > 0) {  // keep the partial line, read more after it
        std::memmove(buf_, buf_ + begin_, end_ - begin_);
        end_ -= begin_;
        begin_ = 0;
      }
      if (end_ == sizeof buf_ - 1) FailAt(path_, "a line longer than 4 KiB");
      const long n = semihosting::Read(handle_, buf_ + end_, sizeof buf_ - 1 - end_);
      if (n < 0) FailAt(path_, "read error");
      if (n == 0) {
        if (end_ == begin_) return nullptr;
        buf_[end_] = '\0';  // a last line without its newline
        const char* line = buf_ + begin_;
        begin_ = end_;
        return line;
      }
      end_ += static_cast<std::size_t>(n);
    }
  }

 private:
  const char* path_;
  int handle_;
  char buf_[4096];
  std::size_t begin_ = 0, end_ = 0;
};

// A whole (small) host file, at start-up.
std::string ReadWhole(const char* path) {
  const int h = semihosting::OpenRead(path);
  if (h < 0) FailAt(path, "cannot open");
  const long n = semihosting::FileLength(h);
  if (n < 0 || n > (1 << 20)) FailAt(path, "not a file of at most 1 MiB");
  std::string text(static_cast<std::size_t>(n), '\0');
  if (n > 0 && semihosting::Read(h, text.data(), text.size()) != n) FailAt(path, "read error");
  semihosting::Close(h);
  return text;
}

}  // namespace

int RunReplay(const char* dir) {
  char path[512];
  std::snprintf(path, sizeof path, "%s/robot.txt", dir);
  robot::ReplayRobot recorded;
  const std::string problem = robot::ParseReplayRobot(ReadWhole(path), &recorded);
  if (!problem.empty()) FailAt(dir, problem.c_str());
  const int width = recorded.config.camera.width_px, height = recorded.config.camera.height_px;
  const auto child = std::make_unique<robot::ChildRobot>(
      recorded.config, recorded.calibration, recorded.mode, robot::FrameSource::kDetections);
  vision::StreamingDetector detector(recorded.config.detector, width, height,
                                     recorded.frame_format);
  std::snprintf(path, sizeof path, "%s/inputs.txt", dir);
  const auto inputs = std::make_unique<LineReader>(path);  // its 4 KiB buffer off the stack
  SealHeap();

  std::uint64_t detector_ticks = 0, frames = 0;
  for (std::uint32_t line_number = 1;; ++line_number) {
    const char* line = inputs->Next();
    if (line == nullptr) break;
    robot::ChildInputs in;
    std::uint32_t step = 0;
    bool has_frame = false;
    if (!robot::ParseReplayInputs(line, &step, &has_frame, &in)) {
      char what[64];
      std::snprintf(what, sizeof what, "line %lu is not a step's inputs",
                    static_cast<unsigned long>(line_number));
      FailAt(path, what);
    }
    vision::Detection detection;
    if (has_frame) {
      char frame_path[600];
      std::snprintf(frame_path, sizeof frame_path, "%s/frames/%06lu.raw", dir,
                    static_cast<unsigned long>(step));
      detection = StreamFrameFile(frame_path, detector, &detector_ticks);
      in.detection = &detection;
      in.detection_width_px = width;
      in.detection_height_px = height;
      ++frames;
    }
    const robot::ChildOutputs out = child->Step(in);
    char text[256];
    const int n = robot::FormatReplayOutputs(text, sizeof text, step, out, child->task().state);
    if (n > 0) semihosting::WriteOut(text, static_cast<std::size_t>(n));
  }
  char summary[200];
  std::snprintf(
      summary, sizeof summary,
      "mdock_child_m7: replay frames=%lu detector_ticks=%lu stack_bytes=%u heap_bytes=%u\n",
      static_cast<unsigned long>(frames), static_cast<unsigned long>(detector_ticks),
      static_cast<unsigned>(StackUsedBytes()), static_cast<unsigned>(HeapUsedBytes()));
  semihosting::WriteErr(summary);
  return 0;
}

}  // namespace mdock::firmware
