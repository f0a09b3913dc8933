#include "sim/image_io.h"

#include <filesystem>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/atomic_file.h"
#include "common/error.h"

namespace asl::sim {
namespace {

TEST(ImageIo, RgbAndDepthRoundTrip) {
  RgbdImage image;
  image.width = 3;
  image.height = 2;
  image.rgb = {255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 20, 30, 40, 50, 60, 70, 80, 90};
  image.depth_m = {0.5f, 1.234f, 0.0f, std::numeric_limits<float>::infinity(), 4.0f, 65.6f};
  const auto dir = std::filesystem::temp_directory_path() / "asl_image_io_test";
  std::filesystem::create_directories(dir);
  WriteRgbPng(dir / "rgb.png", image);
  WriteDepthPng(dir / "depth.png", image);
  const PngImage rgb = ReadPng(dir / "rgb.png");
  EXPECT_EQ(rgb.width, 3);
  EXPECT_EQ(rgb.channels, 3);
  EXPECT_EQ(rgb.bit_depth, 8);
  EXPECT_EQ(std::vector<uint16_t>(image.rgb.begin(), image.rgb.end()), rgb.samples);
  const PngImage depth = ReadPng(dir / "depth.png");
  EXPECT_EQ(depth.bit_depth, 16);
  EXPECT_EQ(depth.samples, (std::vector<uint16_t>{500, 1234, 0, 0, 4000, 65535}));
  WriteDepthPng(dir / "depth8.png", image, DepthPngFormat::kGray8, 4.0);
  const PngImage gray = ReadPng(dir / "depth8.png");
  EXPECT_EQ(gray.bit_depth, 8);
  EXPECT_EQ(gray.samples[2], 0);   // no reading is black
  EXPECT_EQ(gray.samples[4], 32);  // the far end
  EXPECT_GT(gray.samples[0], gray.samples[1]);
}

TEST(ImageIo, BadFilesNameThemselves) {
  const auto path = std::filesystem::temp_directory_path() / "asl_not_a.png";
  WriteFileAtomically(path, "hello");
  EXPECT_THAT([&] { ReadPng(path); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("asl_not_a.png")));
}

}  // namespace
}  // namespace asl::sim
