#include "png_decode.h"

#include <libdeflate.h>

#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

#include "omni3d/io/error.h"

namespace omni3d::png {
namespace {

// The Paeth predictor (PNG specification, section 9.4) of left a, up b and up-left c: the one of
// the three nearest to a + b - c, ties to a, then b. Without branches: the rows of a render pick
// it often, and its comparisons are unpredictable.
inline unsigned paeth(int a, int b, int c) {
  const int pa = std::abs(b - c), pb = std::abs(a - c), pc = std::abs(a + b - 2 * c);
  const int nearer = pb < pa ? b : a, nearer_distance = pb < pa ? pb : pa;
  return static_cast<unsigned>(pc < nearer_distance ? c : nearer);
}

// Row `row` (its `bytes` bytes after the filter byte) unfiltered in place, `prior` the row above
// unfiltered (zeros above the first), `bpp` bytes a pixel (section 9.2). false: no such filter.
bool unfilter_row(int filter, unsigned char* row, const unsigned char* prior, std::size_t bytes,
                  std::size_t bpp) {
  const auto at = [](unsigned v) { return static_cast<unsigned char>(v); };
  switch (filter) {
    case 0:  // None
      return true;
    case 1:  // Sub
      for (std::size_t i = bpp; i < bytes; ++i) row[i] = at(row[i] + row[i - bpp]);
      return true;
    case 2:  // Up
      for (std::size_t i = 0; i < bytes; ++i) row[i] = at(row[i] + prior[i]);
      return true;
    case 3:  // Average
      for (std::size_t i = 0; i < bpp; ++i) row[i] = at(row[i] + (prior[i] >> 1));
      for (std::size_t i = bpp; i < bytes; ++i) {
        row[i] = at(row[i] + ((row[i - bpp] + prior[i]) >> 1));
      }
      return true;
    case 4:  // Paeth
      for (std::size_t i = 0; i < bpp; ++i) row[i] = at(row[i] + prior[i]);
      for (std::size_t i = bpp; i < bytes; ++i) {
        row[i] = at(row[i] + paeth(row[i - bpp], prior[i], prior[i - bpp]));
      }
      return true;
    default:
      return false;
  }
}

// `filtered` (height rows of a filter byte and `bytes` bytes) inflated from the zlib stream.
void inflate(const PlainPng& png, std::vector<unsigned char>* filtered,
             const std::filesystem::path& file) {
  const std::unique_ptr<libdeflate_decompressor, void (*)(libdeflate_decompressor*)> inflater(
      libdeflate_alloc_decompressor(), libdeflate_free_decompressor);
  if (!inflater) throw std::bad_alloc();
  // The exact size: fewer bytes is LIBDEFLATE_SHORT_OUTPUT, more LIBDEFLATE_INSUFFICIENT_SPACE.
  const libdeflate_result result =
      libdeflate_zlib_decompress(inflater.get(), png.zlib_data.data(), png.zlib_data.size(),
                                 filtered->data(), filtered->size(), nullptr);
  if (result == LIBDEFLATE_SUCCESS) return;
  const std::string image = " bytes than the " + std::to_string(png.width) + " x " +
                            std::to_string(png.height) + " image of its IHDR";
  throw InputError(file.string(), 0, "",
                   "cannot decode image: the PNG's pixel data " +
                       (result == LIBDEFLATE_SHORT_OUTPUT ? "is cut short: fewer" + image
                        : result == LIBDEFLATE_INSUFFICIENT_SPACE
                            ? "is too long: more" + image
                            : std::string("is damaged (not a zlib stream, or its checksum does "
                                          "not match)")));
}

// Row y of the unfiltered data into the image: 16-bit samples from big-endian.
void copy_row(const unsigned char* from, std::size_t bytes, int bit_depth, unsigned char* to) {
  if (bit_depth == 8) {
    std::memcpy(to, from, bytes);
    return;
  }
  auto* samples = reinterpret_cast<std::uint16_t*>(to);
  for (std::size_t i = 0; i < bytes / 2; ++i) {
    samples[i] = static_cast<std::uint16_t>(from[2 * i] << 8 | from[2 * i + 1]);
  }
}

}  // namespace

cv::Mat decode(const PlainPng& png, const std::filesystem::path& file) {
  const int channels = png.colour_type == 2 ? 3 : 1;
  const std::size_t bpp = static_cast<std::size_t>(channels * png.bit_depth / 8);
  const std::size_t bytes = bpp * png.width, stride = bytes + 1;
  std::vector<unsigned char> filtered(stride * png.height);
  inflate(png, &filtered, file);
  cv::Mat image(static_cast<int>(png.height), static_cast<int>(png.width),
                CV_MAKETYPE(png.bit_depth == 8 ? CV_8U : CV_16U, channels));
  const std::vector<unsigned char> zeros(bytes, 0);
  const unsigned char* prior = zeros.data();
  for (std::size_t y = 0; y < png.height; ++y) {
    unsigned char* row = filtered.data() + y * stride;
    if (!unfilter_row(row[0], row + 1, prior, bytes, bpp)) {
      throw InputError(file.string(), 0, "",
                       "cannot decode image: row " + std::to_string(y) +
                           " of the PNG has filter type " + std::to_string(row[0]) +
                           " (the types are 0-4)");
    }
    copy_row(row + 1, bytes, png.bit_depth, image.ptr(static_cast<int>(y)));
    prior = row + 1;
  }
  return image;
}

}  // namespace omni3d::png
