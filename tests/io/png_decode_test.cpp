// Plain PNGs (8 or 16 bits, grey or RGB) are decoded by omni3d's own reader (io/src/png_decode.h:
// libdeflate and the row filters of the PNG specification, section 9). PNGs built here, with the
// filter of each row chosen, are read as libpng (through OpenCV) reads them; pixel data that is
// damaged, cut short, too long or of an unknown filter is refused naming the file, and no
// damage makes it crash or read pixels that libpng would not.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "input_error_of.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/image_io.h"

namespace omni3d {
namespace {
namespace fs = std::filesystem;

using omni3d::testing::input_error_of;
using omni3d::testing::scratch_dir;

void put_u32(std::string* out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out->push_back(static_cast<char>(v >> shift & 255));
}

std::string chunk(const std::string& type, const std::string& data) {
  std::string out;
  put_u32(&out, static_cast<std::uint32_t>(data.size()));
  out += type + data;
  uLong crc = crc32(0L, Z_NULL, 0);
  crc = crc32(crc, reinterpret_cast<const Bytef*>(out.data() + 4),
              static_cast<uInt>(4 + data.size()));
  put_u32(&out, static_cast<std::uint32_t>(crc));
  return out;
}

std::string zlib(const std::string& raw) {
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string out(size, '\0');
  EXPECT_EQ(
      compress2(reinterpret_cast<Bytef*>(out.data()), &size,
                reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(raw.size()), 6),
      Z_OK);
  out.resize(size);
  return out;
}

// A PNG of `image`'s size and type (8/16-bit, 1/3 channels) around the zlib stream `idat`, split
// into IDAT chunks of at most 1000 bytes.
std::string png_file(const cv::Mat& image, const std::string& idat) {
  std::string ihdr;
  put_u32(&ihdr, static_cast<std::uint32_t>(image.cols));
  put_u32(&ihdr, static_cast<std::uint32_t>(image.rows));
  ihdr.push_back(static_cast<char>(image.depth() == CV_16U ? 16 : 8));
  ihdr.push_back(static_cast<char>(image.channels() == 3 ? 2 : 0));
  ihdr += std::string(3, '\0');  // deflate, adaptive filtering, not interlaced
  std::string out = "\x89PNG\r\n\x1a\n" + chunk("IHDR", ihdr);
  for (std::size_t at = 0; at < idat.size(); at += 1000)
    out += chunk("IDAT", idat.substr(at, 1000));
  return out + chunk("IEND", "");
}

// The PNG predictors of section 9 (left a, up b, up-left c), the encoder's side.
int predictor(int filter, int a, int b, int c) {
  switch (filter) {
    case 1:
      return a;
    case 2:
      return b;
    case 3:
      return (a + b) / 2;
    case 4: {
      const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
      return pa <= pb && pa <= pc ? a : (pb <= pc ? b : c);
    }
    default:
      return 0;
  }
}

// The image's rows as a PNG stores them (big-endian samples), row y filtered with filters[y % n].
std::string filtered_rows(const cv::Mat& image, const std::vector<int>& filters) {
  const int bpp = static_cast<int>(image.elemSize());
  const int bytes = image.cols * bpp;
  std::vector<unsigned char> prior(bytes, 0), row(bytes);
  std::string out;
  for (int y = 0; y < image.rows; ++y) {
    for (int i = 0; i < bytes; ++i) {
      const unsigned char* p = image.ptr(y) + i;
      row[i] = image.depth() == CV_16U ? p[i % 2 == 0 ? 1 : -1] : *p;  // to big-endian
    }
    const int filter = filters[y % filters.size()];
    out.push_back(static_cast<char>(filter));
    for (int i = 0; i < bytes; ++i) {
      const int a = i >= bpp ? row[i - bpp] : 0, c = i >= bpp ? prior[i - bpp] : 0;
      out.push_back(static_cast<char>(row[i] - predictor(filter, a, prior[i], c)));
    }
    prior = row;
  }
  return out;
}

// Samples below `values` (0: the whole range): few values make the predictors' ties common.
cv::Mat random_image(int type, int seed, int values = 0) {
  cv::Mat image(23, 17, type);
  cv::RNG rng(seed);
  rng.fill(image, cv::RNG::UNIFORM, 0,
           values > 0 ? values : (CV_MAT_DEPTH(type) == CV_8U ? 256 : 65536));
  return image;
}

// libpng's pixels, channel 0 first (OpenCV gives BGR); empty when it refuses the file.
cv::Mat libpng_read(const fs::path& file) {
  cv::Mat image = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
  if (image.channels() == 3) cv::cvtColor(image, image, cv::COLOR_BGR2RGB);
  return image;
}

TEST(PngDecode, EveryRowFilterReadsAsLibpngReadsIt) {
  const fs::path dir = scratch_dir("png_filters");
  for (const int type : {CV_8UC1, CV_16UC1, CV_8UC3, CV_16UC3}) {
    for (const int values : {0, 3, 300}) {
      SCOPED_TRACE(std::to_string(type) + " " + std::to_string(values));
      const cv::Mat image = random_image(type, type, values);
      const fs::path file = dir / "filters.png";
      write_file_atomic(file, png_file(image, zlib(filtered_rows(image, {0, 1, 2, 3, 4, 4, 3}))));
      const cv::Mat ours = read_image(file), libpng = libpng_read(file);
      ASSERT_EQ(ours.type(), type);
      ASSERT_EQ(libpng.type(), type);
      EXPECT_EQ(cv::norm(ours, image, cv::NORM_INF), 0.0);
      EXPECT_EQ(cv::norm(libpng, image, cv::NORM_INF), 0.0);
    }
  }
  fs::remove_all(dir);
}

TEST(PngDecode, DamagedShortLongOrUnknownlyFilteredPixelDataIsRefusedNamingTheFile) {
  const fs::path dir = scratch_dir("png_damaged");
  const cv::Mat image = random_image(CV_16UC1, 3);
  const std::string rows = filtered_rows(image, {1, 2});
  const fs::path file = dir / "bad.png";
  const auto error = [&](const std::string& idat) {
    write_file_atomic(file, png_file(image, idat));
    return input_error_of([&] { read_image(file); });
  };
  const std::string cannot = file.string() + ": cannot decode image: the PNG's pixel data ";
  EXPECT_EQ(error(zlib(rows.substr(0, rows.size() - 1))),
            cannot + "is cut short: fewer bytes than the 17 x 23 image of its IHDR");
  EXPECT_EQ(error(zlib(rows + '\0')),
            cannot + "is too long: more bytes than the 17 x 23 image of its IHDR");
  std::string flipped = zlib(rows);
  flipped[flipped.size() / 2] ^= 0x10;
  EXPECT_EQ(error(flipped),
            cannot + "is damaged (not a zlib stream, or its checksum does not match)");
  EXPECT_EQ(error(std::string(200, 'x')),
            cannot + "is damaged (not a zlib stream, or its checksum does not match)");
  std::string unknown = rows;
  unknown[5 * (1 + 2 * 17)] = 7;  // row 5's filter byte
  EXPECT_EQ(error(zlib(unknown)), file.string() +
                                      ": cannot decode image: row 5 of the PNG has filter type 7 "
                                      "(the types are 0-4)");
  fs::remove_all(dir);
}

// Bytes changed at random, in the rows before compression (filter types, samples) or in the zlib
// stream (the CRCs made to match): each file is refused (InputError), or read as the pixels that
// libpng reads from it.
TEST(PngDecode, NoDamageReadsOtherPixelsThanLibpngReads) {
  const fs::path dir = scratch_dir("png_mutations");
  const cv::Mat image = random_image(CV_16UC3, 5, 40);
  const std::string rows = filtered_rows(image, {0, 1, 2, 3, 4});
  cv::RNG rng(11);
  int refused = 0, read = 0;
  const auto mutate = [&](std::string bytes) {
    for (int k = 0, n = 1 + rng.uniform(0, 3); k < n; ++k) {
      bytes[rng.uniform(0, static_cast<int>(bytes.size()))] ^=
          static_cast<char>(1 << rng.uniform(0, 8));
    }
    return bytes;
  };
  for (int trial = 0; trial < 200; ++trial) {
    const fs::path file = dir / "m.png";
    std::ofstream(file, std::ios::binary)
        << png_file(image, trial % 2 ? mutate(zlib(rows)) : zlib(mutate(rows)));
    cv::Mat ours;
    const std::string why = input_error_of([&] { ours = read_image(file); });
    if (!why.empty()) {
      EXPECT_EQ(why.rfind(file.string() + ": cannot decode image: ", 0), 0u) << why;
      ++refused;
      continue;
    }
    ++read;
    const cv::Mat libpng = libpng_read(file);
    ASSERT_FALSE(libpng.empty()) << "read what libpng refuses, trial " << trial;
    EXPECT_EQ(cv::norm(ours, libpng, cv::NORM_INF), 0.0) << trial;
  }
  EXPECT_GT(refused, 50);
  EXPECT_GT(read, 50);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace omni3d
