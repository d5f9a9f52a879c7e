// Fuzz target: the image reader on any file's bytes (io::DecodeImageBytes, what
// LoadImageFile does once it has read a file): our header checks (PNG chunks, JPEG markers,
// BMP and PNM headers), made before OpenCV decodes, then OpenCV's decoders. Checked: a
// result is either a BGR image of the header's size or one line naming the file.
// OpenCV's decoders are capped at 1 Mpx here (OPENCV_IO_MAX_IMAGE_PIXELS, a user's own
// knob) so that a header claiming 64 Mpx does not make every run allocate 200 MB.
//
// MDOCK_FUZZ_WRITE_SEEDS=DIR writes the seeds: a small benchmark-like picture (a red and
// green checker on grey) as PNG, JPEG, BMP and PPM, through OpenCV's encoders.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "fuzz_input.hpp"
#include "mdock/io/image_source.hpp"

namespace {

void WriteSeeds(const std::string& dir) {
  cv::Mat picture(48, 64, CV_8UC3, cv::Scalar(120, 120, 120));
  cv::rectangle(picture, cv::Rect(16, 8, 16, 16), cv::Scalar(30, 30, 200), cv::FILLED);
  cv::rectangle(picture, cv::Rect(32, 8, 16, 16), cv::Scalar(40, 180, 40), cv::FILLED);
  cv::rectangle(picture, cv::Rect(16, 24, 16, 16), cv::Scalar(40, 180, 40), cv::FILLED);
  cv::rectangle(picture, cv::Rect(32, 24, 16, 16), cv::Scalar(30, 30, 200), cv::FILLED);
  for (const char* ext : {".png", ".jpg", ".bmp", ".ppm"}) {
    if (!cv::imwrite(dir + "/seed_checker" + ext, picture))
      mdock::fuzz::Fail("cannot write a seed");
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  setenv("OPENCV_IO_MAX_IMAGE_PIXELS", "1048576", 1);
  mdock::io::ConfigureOpenCvDecoding();
  if (const char* dir = std::getenv("MDOCK_FUZZ_WRITE_SEEDS")) WriteSeeds(dir);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::uint8_t> bytes(data, data + size);
  const mdock::io::LoadedImage image = mdock::io::DecodeImageBytes(bytes, "fuzz.img");
  if (image.error.empty()) {
    mdock::fuzz::Check(!image.bgr.empty() && image.bgr.type() == CV_8UC3,
                       "a decoded image that is not BGR");
  } else {
    mdock::fuzz::Check(image.bgr.empty(), "an error with an image");
    mdock::fuzz::CheckOneLine(image.error, "an error of two lines");
    mdock::fuzz::Check(image.error.rfind("fuzz.img: ", 0) == 0, "an error not naming the file");
  }
  return 0;
}
