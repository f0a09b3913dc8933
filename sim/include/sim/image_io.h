#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/rasterizer.h"

/// @file
/// PNG files of camera images (libpng), written atomically.

namespace asl::sim {

/// A decoded PNG: 8- or 16-bit samples, 1 (gray) or 3 (RGB) channels, row-major.
struct PngImage {
  int width = 0;
  int height = 0;
  int channels = 0;               ///< 1 or 3
  int bit_depth = 0;              ///< 8 or 16
  std::vector<uint16_t> samples;  ///< H x W x channels, each in [0, 2^bit_depth)
};

/// The PNG file bytes of an image. `samples` holds H x W x channels values; 8-bit images use
/// the low byte. @pre channels is 1 or 3 and bit_depth 8 or 16.
std::string EncodePng(int width, int height, int channels, int bit_depth,
                      const std::vector<uint16_t>& samples);
/// Decodes PNG bytes (gray or RGB, 8 or 16 bit). @throws InputError naming `source`.
PngImage DecodePng(const std::string& bytes, const std::string& source);
/// Reads a PNG file. @throws InputError naming the file.
PngImage ReadPng(const std::filesystem::path& path);

/// How depth is written.
enum class DepthPngFormat {
  kMillimetres16,  ///< 16-bit gray, depth in mm, 0 = no reading (the ROS/OpenNI convention)
  kGray8,          ///< 8-bit gray for eyes: near white, far dark, no reading black
};

/// Writes the colour of an image as an 8-bit RGB PNG, atomically. @throws InputError.
void WriteRgbPng(const std::filesystem::path& path, const RgbdImage& image);
/// Writes the depth of an image, atomically. Non-finite or non-positive depths are "no reading";
/// kGray8 maps (0, max_depth_m] linearly to 255..32. @throws InputError.
void WriteDepthPng(const std::filesystem::path& path, const RgbdImage& image,
                   DepthPngFormat format = DepthPngFormat::kMillimetres16,
                   double max_depth_m = 4.0);

}  // namespace asl::sim
