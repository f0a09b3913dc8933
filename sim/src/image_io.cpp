#include "sim/image_io.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <png.h>

#include "common/assert.h"
#include "common/atomic_file.h"
#include "common/error.h"

namespace asl::sim {
namespace {

void AppendBytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}

void NoFlush(png_structp) {}

struct ReadCursor {
  const std::string* bytes = nullptr;
  size_t offset = 0;
};

void ReadBytes(png_structp png, png_bytep data, png_size_t length) {
  auto* cursor = static_cast<ReadCursor*>(png_get_io_ptr(png));
  if (cursor->offset + length > cursor->bytes->size()) png_error(png, "truncated PNG data");
  std::memcpy(data, cursor->bytes->data() + cursor->offset, length);
  cursor->offset += length;
}

[[noreturn]] void OnPngError(png_structp png, png_const_charp message) {
  auto* error = static_cast<std::string*>(png_get_error_ptr(png));
  *error = message;
  png_longjmp(png, 1);
}

void OnPngWarning(png_structp, png_const_charp) {}

}  // namespace

std::string EncodePng(int width, int height, int channels, int bit_depth,
                      const std::vector<uint16_t>& samples) {
  ASL_DEMAND(width > 0 && height > 0 && (channels == 1 || channels == 3) &&
             (bit_depth == 8 || bit_depth == 16));
  ASL_DEMAND(samples.size() == static_cast<size_t>(width) * height * channels);
  // rows in PNG byte order (16-bit samples are big-endian)
  const size_t row_bytes = static_cast<size_t>(width) * channels * (bit_depth / 8);
  std::vector<png_byte> data(row_bytes * height);
  for (size_t i = 0; i < samples.size(); ++i) {
    if (bit_depth == 8) {
      data[i] = static_cast<png_byte>(samples[i] & 0xff);
    } else {
      data[2 * i] = static_cast<png_byte>(samples[i] >> 8);
      data[2 * i + 1] = static_cast<png_byte>(samples[i] & 0xff);
    }
  }
  std::vector<png_bytep> rows(height);
  for (int r = 0; r < height; ++r) rows[r] = data.data() + r * row_bytes;

  std::string out;
  std::string error;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, OnPngError, OnPngWarning);
  ASL_DEMAND(png != nullptr);
  png_infop info = png_create_info_struct(png);
  ASL_DEMAND(info != nullptr);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    ASL_DEMAND(!"libpng failed to encode an in-memory image");
  }
  png_set_write_fn(png, &out, AppendBytes, NoFlush);
  png_set_IHDR(png, info, width, height, bit_depth,
               channels == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_rows(png, info, rows.data());
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

PngImage DecodePng(const std::string& bytes, const std::string& source) {
  ThrowUnless(
      bytes.size() >= 8 && png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) == 0,
      source + ": not a PNG file (bad signature)");
  std::string error;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, OnPngError, OnPngWarning);
  ASL_DEMAND(png != nullptr);
  png_infop info = png_create_info_struct(png);
  ASL_DEMAND(info != nullptr);
  ReadCursor cursor{&bytes, 0};
  PngImage image;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError(source + ": cannot decode PNG (" + error + ")");
  }
  png_set_read_fn(png, &cursor, ReadBytes);
  png_read_png(png, info, PNG_TRANSFORM_STRIP_ALPHA | PNG_TRANSFORM_EXPAND, nullptr);
  const int color_type = png_get_color_type(png, info);
  image.width = static_cast<int>(png_get_image_width(png, info));
  image.height = static_cast<int>(png_get_image_height(png, info));
  image.bit_depth = png_get_bit_depth(png, info);
  image.channels = png_get_channels(png, info);
  const bool supported = (color_type == PNG_COLOR_TYPE_GRAY || color_type == PNG_COLOR_TYPE_RGB) &&
                         (image.bit_depth == 8 || image.bit_depth == 16);
  if (supported) {
    png_bytepp rows = png_get_rows(png, info);
    const size_t per_row = static_cast<size_t>(image.width) * image.channels;
    image.samples.resize(per_row * image.height);
    for (int r = 0; r < image.height; ++r) {
      for (size_t i = 0; i < per_row; ++i) {
        image.samples[r * per_row + i] =
            image.bit_depth == 8 ? rows[r][i]
                                 : static_cast<uint16_t>(rows[r][2 * i] << 8 | rows[r][2 * i + 1]);
      }
    }
  }
  png_destroy_read_struct(&png, &info, nullptr);
  ThrowUnless(supported, source + ": only 8- or 16-bit gray or RGB PNGs are read");
  return image;
}

PngImage ReadPng(const std::filesystem::path& path) {
  return DecodePng(ReadFile(path), path.string());
}

void WriteRgbPng(const std::filesystem::path& path, const RgbdImage& image) {
  ASL_DEMAND(image.rgb.size() == static_cast<size_t>(image.width) * image.height * 3);
  const std::vector<uint16_t> samples(image.rgb.begin(), image.rgb.end());
  WriteFileAtomically(path, EncodePng(image.width, image.height, 3, 8, samples));
}

void WriteDepthPng(const std::filesystem::path& path, const RgbdImage& image, DepthPngFormat format,
                   double max_depth_m) {
  ASL_DEMAND(image.depth_m.size() == static_cast<size_t>(image.width) * image.height);
  ThrowUnless(max_depth_m > 0.0, path.string() + ": the depth image's max_depth_m must be > 0");
  std::vector<uint16_t> samples(image.depth_m.size(), 0);
  for (size_t i = 0; i < samples.size(); ++i) {
    const double depth = image.depth_m[i];
    if (!std::isfinite(depth) || depth <= 0.0) continue;
    if (format == DepthPngFormat::kMillimetres16) {
      samples[i] = static_cast<uint16_t>(std::min(65535.0, std::round(depth * 1000.0)));
    } else {
      const double t = std::min(1.0, depth / max_depth_m);
      samples[i] = static_cast<uint16_t>(std::lround(255.0 - t * (255.0 - 32.0)));
    }
  }
  const int bits = format == DepthPngFormat::kMillimetres16 ? 16 : 8;
  WriteFileAtomically(path, EncodePng(image.width, image.height, 1, bits, samples));
}

}  // namespace asl::sim
