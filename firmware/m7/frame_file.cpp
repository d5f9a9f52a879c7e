#include "frame_file.hpp"

#include <cstdio>

#include "board.hpp"
#include "semihosting.hpp"

namespace mdock::firmware {

vision::Detection StreamFrameFile(const char* path, vision::StreamingDetector& detector,
                                  std::uint64_t* ticks) {
  const int width = detector.width_px(), height = detector.height_px();
  const std::size_t row_bytes =
      static_cast<std::size_t>(width) * vision::BytesPerPixel(detector.format());
  const int handle = semihosting::OpenRead(path);
  if (handle < 0) FailAt(path, "cannot open");
  const long need = static_cast<long>(row_bytes) * height;
  const long length = semihosting::FileLength(handle);
  if (length != need) {
    char what[128];
    std::snprintf(what, sizeof what, "%ld bytes, a %dx%d %s frame is %ld", length, width, height,
                  vision::ToString(detector.format()), need);
    FailAt(path, what);
  }
  std::uint64_t t0 = Ticks();
  detector.BeginFrame();
  *ticks += Ticks() - t0;
  for (int v = 0; v < height; ++v) {
    if (semihosting::Read(handle, detector.RowBuffer(), row_bytes) !=
        static_cast<long>(row_bytes)) {
      FailAt(path, "read error");
    }
    t0 = Ticks();
    detector.CommitRow();
    *ticks += Ticks() - t0;
  }
  t0 = Ticks();
  const vision::Detection d = detector.EndFrame();
  *ticks += Ticks() - t0;
  semihosting::Close(handle);
  return d;
}

}  // namespace mdock::firmware
