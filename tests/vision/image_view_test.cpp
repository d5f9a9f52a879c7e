#include "mdock/vision/image_view.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace mdock::vision {
namespace {

TEST(ImageView, CheckRejectsEachKindOfBadView) {
  std::vector<std::uint8_t> buf(64 * 48 * 3);
  ImageView ok = ImageView::Packed(buf.data(), 64, 48, PixelFormat::kRgb888);
  EXPECT_EQ(ok.Check(), ImageViewError::kOk);
  ImageView v = ok;
  v.data = nullptr;
  EXPECT_EQ(v.Check(), ImageViewError::kNullData);
  v = ok;
  v.width_px = 0;
  EXPECT_EQ(v.Check(), ImageViewError::kNonPositiveSize);
  v = ok;
  v.height_px = -3;
  EXPECT_EQ(v.Check(), ImageViewError::kNonPositiveSize);
  v = ok;
  v.width_px = kMaxImageSidePx + 1;
  v.stride_bytes = 3 * v.width_px;
  EXPECT_EQ(v.Check(), ImageViewError::kTooLarge);
  v = ok;
  v.stride_bytes = 64 * 3 - 1;
  EXPECT_EQ(v.Check(), ImageViewError::kStrideTooSmall);
  v = ImageView::Packed(buf.data(), 63, 48, PixelFormat::kYuyv);
  EXPECT_EQ(v.Check(), ImageViewError::kOddWidthForYuyv);
}

TEST(ImageView, DecodesEachFormat) {
  const std::uint8_t rgb[] = {10, 20, 30};
  EXPECT_EQ(DecodePixel(ImageView::Packed(rgb, 1, 1, PixelFormat::kRgb888), 0, 0).g, 20);
  const Rgb bgr = DecodePixel(ImageView::Packed(rgb, 1, 1, PixelFormat::kBgr888), 0, 0);
  EXPECT_EQ(bgr.r, 30);
  EXPECT_EQ(bgr.b, 10);
  // RGB565 little-endian: pure red 0xF800, pure green 0x07E0.
  const std::uint8_t rgb565[] = {0x00, 0xF8, 0xE0, 0x07};
  const ImageView v565 = ImageView::Packed(rgb565, 2, 1, PixelFormat::kRgb565);
  EXPECT_EQ(DecodePixel(v565, 0, 0).r, 255);
  EXPECT_EQ(DecodePixel(v565, 0, 0).g, 0);
  EXPECT_EQ(DecodePixel(v565, 1, 0).g, 255);
  // YUYV: white (235, 128, 128) and black (16, 128, 128) sharing chroma.
  const std::uint8_t yuyv[] = {235, 128, 16, 128};
  const ImageView vy = ImageView::Packed(yuyv, 2, 1, PixelFormat::kYuyv);
  EXPECT_EQ(DecodePixel(vy, 0, 0).r, 255);
  EXPECT_EQ(DecodePixel(vy, 0, 0).b, 255);
  EXPECT_EQ(DecodePixel(vy, 1, 0).g, 0);
}

TEST(ImageView, CropKeepsStrideAndOffsetsData) {
  std::vector<std::uint8_t> buf(10 * 8 * 3);
  for (std::size_t i = 0; i < buf.size(); ++i) buf[i] = static_cast<std::uint8_t>(i);
  const ImageView v = ImageView::Packed(buf.data(), 10, 8, PixelFormat::kRgb888);
  const ImageView c = v.Crop(3, 2, 4, 5);
  EXPECT_EQ(c.stride_bytes, v.stride_bytes);
  EXPECT_EQ(DecodePixel(c, 0, 0).r, DecodePixel(v, 3, 2).r);
  EXPECT_EQ(DecodePixel(c, 3, 4).b, DecodePixel(v, 6, 6).b);
}

}  // namespace
}  // namespace mdock::vision
