#include "mdock/camera/raw_frame_file.hpp"

#include <sys/stat.h>

#include <stdexcept>

namespace mdock::camera {

std::size_t RawFrameFormat::frame_bytes() const {
  return static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px) *
         static_cast<std::size_t>(vision::BytesPerPixel(format));
}

RawFrameReader::RawFrameReader(const std::string& path, const RawFrameFormat& format)
    : format_(format) {
  const std::string what = path + " (raw " + vision::ToString(format.format) + " frames of " +
                           std::to_string(format.width_px) + "x" +
                           std::to_string(format.height_px) + ")";
  static const std::uint8_t kProbe = 0;
  const vision::ImageViewError shape =
      vision::ImageView::Packed(&kProbe, format.width_px, format.height_px, format.format).Check();
  if (shape != vision::ImageViewError::kOk)
    throw std::runtime_error(what + ": " + vision::ToString(shape));
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
    throw std::runtime_error(path + ": cannot open the file");
  const auto size = static_cast<std::size_t>(st.st_size);
  const std::size_t frame = format.frame_bytes();
  if (size == 0) throw std::runtime_error(what + ": the file is empty");
  if (size % frame != 0) {
    throw std::runtime_error(what + ": " + std::to_string(size) +
                             " bytes is not a whole number of " + std::to_string(frame) +
                             "-byte frames");
  }
  frame_count_ = size / frame;
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) throw std::runtime_error(path + ": cannot open the file");
}

RawFrameReader::~RawFrameReader() {
  if (file_) std::fclose(file_);
}

bool RawFrameReader::Next(std::vector<std::uint8_t>& bytes, vision::ImageView* view) {
  const std::size_t frame = format_.frame_bytes();
  bytes.resize(frame);
  if (frames_read_ == frame_count_ || std::fread(bytes.data(), 1, frame, file_) != frame)
    return false;
  ++frames_read_;
  *view =
      vision::ImageView::Packed(bytes.data(), format_.width_px, format_.height_px, format_.format);
  return true;
}

RawFrameFile::RawFrameFile(const std::string& path, const RawFrameFormat& format, double rate_hz)
    : ThreadedFrameSource(path), reader_(path, format) {
  Start(rate_hz > 0 ? 1.0 / rate_hz : 0.0);
}

RawFrameFile::~RawFrameFile() { Stop(); }

bool RawFrameFile::Capture(Frame& frame, std::string& end_reason) {
  if (reader_.Next(frame.bytes, &frame.view)) return true;
  end_reason = "no more frames (" + std::to_string(reader_.frames_read()) + " played)";
  return false;
}

}  // namespace mdock::camera
