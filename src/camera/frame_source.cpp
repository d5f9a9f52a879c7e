#include "mdock/camera/frame_source.hpp"

#include <utility>

#include <chrono>
#include <thread>

#include "mdock/util/clocks.hpp"

namespace mdock::camera {

using util::SteadySeconds;
using util::WallSeconds;

ThreadedFrameSource::~ThreadedFrameSource() { Stop(); }

void ThreadedFrameSource::Start(double period_s) {
  period_s_ = period_s;
  thread_ = std::thread([this] { Run(); });
}

void ThreadedFrameSource::Stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void ThreadedFrameSource::Run() {
  double next_s = SteadySeconds();
  while (!stop_) {
    if (period_s_ > 0) {
      const double wait_s = next_s - SteadySeconds();
      if (wait_s > 0) std::this_thread::sleep_for(std::chrono::duration<double>(wait_s));
      next_s += period_s_;
    }
    std::string reason;
    if (!Capture(captured_, reason)) {
      const std::lock_guard<std::mutex> lock(mutex_);
      end_reason_ = reason;
      ended_ = true;
      return;
    }
    captured_.stamp_s = WallSeconds();
    const std::lock_guard<std::mutex> lock(mutex_);
    std::swap(captured_, ready_);  // the buffers rotate, views and all
    fresh_ = true;
  }
}

bool ThreadedFrameSource::TakeNewest(vision::ImageView* view, double* stamp_s) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!fresh_) return false;
  std::swap(ready_, taken_);
  fresh_ = false;
  *view = taken_.view;
  *stamp_s = taken_.stamp_s;
  return true;
}

std::string ThreadedFrameSource::end_reason() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return end_reason_;
}

}  // namespace mdock::camera
