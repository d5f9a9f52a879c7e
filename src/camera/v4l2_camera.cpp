#include "mdock/camera/v4l2_camera.hpp"

#include <fcntl.h>
#include <linux/videodev2.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace mdock::camera {

namespace {

// ioctl, retried when a signal interrupts it.
int Xioctl(int fd, unsigned long request, void* arg) {
  int r;
  do {
    r = ::ioctl(fd, request, arg);
  } while (r == -1 && errno == EINTR);
  return r;
}

std::uint32_t FourCc(vision::PixelFormat f) {
  return f == vision::PixelFormat::kYuyv ? V4L2_PIX_FMT_YUYV : V4L2_PIX_FMT_RGB565;
}

std::string FourCcText(std::uint32_t c) {
  const char text[5] = {static_cast<char>(c & 0xff), static_cast<char>((c >> 8) & 0xff),
                        static_cast<char>((c >> 16) & 0xff), static_cast<char>((c >> 24) & 0xff),
                        0};
  return text;
}

constexpr unsigned kBufferCount = 4;

}  // namespace

V4l2Camera::V4l2Camera(const std::string& device, const V4l2Format& format)
    : ThreadedFrameSource(device), format_(format) {
  auto fail = [&](const std::string& what) {
    const std::string text = device + ": " + what;
    Close();
    throw std::runtime_error(text);
  };
  if (format.format != vision::PixelFormat::kYuyv &&
      format.format != vision::PixelFormat::kRgb565) {
    fail(std::string("V4L2 capture reads yuyv or rgb565, not ") + vision::ToString(format.format));
  }
  fd_ = ::open(device.c_str(), O_RDWR | O_NONBLOCK);
  if (fd_ < 0) fail(std::string("cannot open: ") + std::strerror(errno));
  v4l2_capability cap{};
  if (Xioctl(fd_, VIDIOC_QUERYCAP, &cap) != 0) fail("not a V4L2 device (VIDIOC_QUERYCAP failed)");
  const std::uint32_t caps =
      (cap.capabilities & V4L2_CAP_DEVICE_CAPS) ? cap.device_caps : cap.capabilities;
  if (!(caps & V4L2_CAP_VIDEO_CAPTURE)) fail("not a video capture device");
  if (!(caps & V4L2_CAP_STREAMING)) fail("does not stream (no V4L2_CAP_STREAMING)");

  v4l2_format fmt{};
  fmt.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  fmt.fmt.pix.width = static_cast<std::uint32_t>(format.width_px);
  fmt.fmt.pix.height = static_cast<std::uint32_t>(format.height_px);
  fmt.fmt.pix.pixelformat = FourCc(format.format);
  fmt.fmt.pix.field = V4L2_FIELD_NONE;
  if (Xioctl(fd_, VIDIOC_S_FMT, &fmt) != 0)
    fail(std::string("VIDIOC_S_FMT refused: ") + std::strerror(errno));
  // The driver may change what it cannot do; the child needs exactly its camera's frames.
  if (fmt.fmt.pix.pixelformat != FourCc(format.format) ||
      fmt.fmt.pix.width != static_cast<std::uint32_t>(format.width_px) ||
      fmt.fmt.pix.height != static_cast<std::uint32_t>(format.height_px)) {
    fail("the driver gives " + std::to_string(fmt.fmt.pix.width) + "x" +
         std::to_string(fmt.fmt.pix.height) + " " + FourCcText(fmt.fmt.pix.pixelformat) + ", not " +
         std::to_string(format.width_px) + "x" + std::to_string(format.height_px) + " " +
         FourCcText(FourCc(format.format)));
  }
  stride_bytes_ = fmt.fmt.pix.bytesperline;
  if (format.rate_hz > 0) {
    v4l2_streamparm parm{};
    parm.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    parm.parm.capture.timeperframe = {
        1000, static_cast<std::uint32_t>(std::lround(format.rate_hz * 1000.0))};
    Xioctl(fd_, VIDIOC_S_PARM, &parm);  // a hint: many drivers have one rate
  }

  v4l2_requestbuffers req{};
  req.count = kBufferCount;
  req.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  req.memory = V4L2_MEMORY_MMAP;
  if (Xioctl(fd_, VIDIOC_REQBUFS, &req) != 0 || req.count < 2)
    fail("no memory-mapped buffers (VIDIOC_REQBUFS)");
  for (unsigned i = 0; i < req.count; ++i) {
    v4l2_buffer buf{};
    buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buf.memory = V4L2_MEMORY_MMAP;
    buf.index = i;
    if (Xioctl(fd_, VIDIOC_QUERYBUF, &buf) != 0) fail("VIDIOC_QUERYBUF failed");
    void* start =
        ::mmap(nullptr, buf.length, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, buf.m.offset);
    if (start == MAP_FAILED) fail(std::string("mmap failed: ") + std::strerror(errno));
    buffers_.push_back({start, buf.length});
    if (Xioctl(fd_, VIDIOC_QBUF, &buf) != 0) fail("VIDIOC_QBUF failed");
  }
  v4l2_buf_type type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  if (Xioctl(fd_, VIDIOC_STREAMON, &type) != 0)
    fail(std::string("VIDIOC_STREAMON failed: ") + std::strerror(errno));
  streaming_ = true;
  Start(0.0);  // the device paces itself
}

V4l2Camera::~V4l2Camera() {
  Stop();
  Close();
}

void V4l2Camera::Close() {
  if (streaming_) {
    v4l2_buf_type type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    Xioctl(fd_, VIDIOC_STREAMOFF, &type);
    streaming_ = false;
  }
  for (const Mapped& m : buffers_) ::munmap(m.start, m.length);
  buffers_.clear();
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

bool V4l2Camera::Capture(Frame& frame, std::string& end_reason) {
  for (;;) {
    if (stopping()) {
      end_reason = "stopped";
      return false;
    }
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, 100);
    if (ready < 0 && errno != EINTR) {
      end_reason = std::string("poll failed: ") + std::strerror(errno);
      return false;
    }
    if (ready <= 0) continue;
    v4l2_buffer buf{};
    buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buf.memory = V4L2_MEMORY_MMAP;
    if (Xioctl(fd_, VIDIOC_DQBUF, &buf) != 0) {
      if (errno == EAGAIN) continue;
      end_reason = std::string("VIDIOC_DQBUF failed: ") + std::strerror(errno);
      return false;
    }
    const std::size_t bytes =
        static_cast<std::size_t>(stride_bytes_) * static_cast<std::size_t>(format_.height_px);
    const bool whole =
        buf.index < buffers_.size() && buf.bytesused >= bytes && !(buf.flags & V4L2_BUF_FLAG_ERROR);
    if (whole) {
      frame.bytes.resize(bytes);
      std::memcpy(frame.bytes.data(), buffers_[buf.index].start, bytes);
    }
    if (Xioctl(fd_, VIDIOC_QBUF, &buf) != 0) {
      end_reason = std::string("VIDIOC_QBUF failed: ") + std::strerror(errno);
      return false;
    }
    if (!whole) continue;  // a torn or short frame: wait for the next
    frame.view = vision::ImageView::Packed(frame.bytes.data(), format_.width_px, format_.height_px,
                                           format_.format);
    frame.view.stride_bytes = stride_bytes_;
    return true;
  }
}

}  // namespace mdock::camera
