#include "mdock/transport/raw_frame_file.hpp"

#include <stdexcept>
#include <sys/stat.h>

namespace mdock::transport {

std::size_t RawFrameFormat::frame_bytes() const {
  return static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px) *
         static_cast<std::size_t>(vision::BytesPerPixel(format));
}

RawFrameFile::RawFrameFile(const std::string& path, const RawFrameFormat& format, double rate_hz)
    : ThreadedFrameSource(path), format_(format) {
  const std::string what = path + " (raw " + vision::ToString(format.format) + " frames of " +
                           std::to_string(format.width_px) + "x" + std::to_string(format.height_px) + ")";
  vision::ImageView probe = vision::ImageView::Packed(reinterpret_cast<const std::uint8_t*>(""), format.width_px,
                                                      format.height_px, format.format);
  if (probe.Check() != vision::ImageViewError::kOk) {
    throw std::runtime_error(what + ": " + vision::ToString(probe.Check()));
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) throw std::runtime_error(path + ": cannot open the file");
  const auto size = static_cast<std::size_t>(st.st_size);
  const std::size_t frame = format.frame_bytes();
  if (size == 0) throw std::runtime_error(what + ": the file is empty");
  if (size % frame != 0) {
    throw std::runtime_error(what + ": " + std::to_string(size) + " bytes is not a whole number of " +
                             std::to_string(frame) + "-byte frames");
  }
  frame_count_ = size / frame;
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) throw std::runtime_error(path + ": cannot open the file");
  Start(rate_hz > 0 ? 1.0 / rate_hz : 0.0);
}

RawFrameFile::~RawFrameFile() {
  Stop();
  if (file_) std::fclose(file_);
}

bool RawFrameFile::Capture(Frame& frame, std::string& end_reason) {
  const std::size_t bytes = format_.frame_bytes();
  frame.bytes.resize(bytes);
  if (frames_read_ == frame_count_ || std::fread(frame.bytes.data(), 1, bytes, file_) != bytes) {
    end_reason = "no more frames (" + std::to_string(frames_read_) + " played)";
    return false;
  }
  ++frames_read_;
  frame.view = vision::ImageView::Packed(frame.bytes.data(), format_.width_px, format_.height_px, format_.format);
  return true;
}

}  // namespace mdock::transport
