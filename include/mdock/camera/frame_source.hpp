// A camera the child reads: frames captured on a thread of their own, so that a stalled
// device never stalls the child's loop (and its watchdog); the loop takes the newest frame
// and older ones are dropped. Implementations: a V4L2 device (v4l2_camera.hpp), a file of
// raw frames (raw_frame_file.hpp), and in the full tool OpenCV's VideoCapture
// (io/video_capture_source.hpp).
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "mdock/vision/image_view.hpp"

namespace mdock::camera {

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // The newest frame since the last call: a view of it, valid until the next call, and
  // when it was captured (system clock, seconds). False if none has come.
  virtual bool TakeNewest(vision::ImageView* view, double* stamp_s) = 0;
  // The source has ended (a file's end, a device's failure); end_reason() says how.
  virtual bool ended() const = 0;
  virtual std::string end_reason() const = 0;
  // What it reads, for messages ("--camera /dev/video0").
  virtual const std::string& name() const = 0;
};

// The thread and the hand-over, for sources that read one frame at a time. Three buffers
// rotate (captured, ready, taken), so nothing is allocated once they are sized.
class ThreadedFrameSource : public FrameSource {
 public:
  ~ThreadedFrameSource() override;
  bool TakeNewest(vision::ImageView* view, double* stamp_s) final;
  bool ended() const final { return ended_; }
  std::string end_reason() const final;
  const std::string& name() const final { return name_; }

 protected:
  struct Frame {
    std::vector<std::uint8_t> bytes;
    vision::ImageView view;  // into bytes
    double stamp_s = 0.0;
  };
  explicit ThreadedFrameSource(std::string name) : name_(std::move(name)) {}
  // Starts the thread; period_s > 0 paces the reads (a file plays at its rate).
  void Start(double period_s);
  // Stops and joins it: call from the derived class's destructor, before its members go.
  void Stop();
  // Blocks until the next frame, read into frame.bytes with frame.view over it; false at
  // the end, with why. A capture that waits on a device returns within a fraction of a
  // second once stopping() is true.
  virtual bool Capture(Frame& frame, std::string& end_reason) = 0;
  bool stopping() const { return stop_; }

 private:
  void Run();

  std::string name_;
  double period_s_ = 0.0;
  std::thread thread_;
  std::atomic<bool> stop_{false}, ended_{false};
  mutable std::mutex mutex_;
  Frame captured_, ready_, taken_;
  bool fresh_ = false;
  std::string end_reason_;
};

}  // namespace mdock::camera
