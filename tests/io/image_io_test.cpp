// read_image picks the reader from the file's first bytes: the content decides, not the name, and
// a file that is no image of a format we read is refused at once with the formats named.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

#include "input_error_of.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/image_io.h"

namespace omni3d {
namespace {
namespace fs = std::filesystem;

using omni3d::testing::input_error_of;
using omni3d::testing::scratch_dir;

cv::Mat gradient() {
  cv::Mat image(6, 8, CV_8UC1);
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) image.at<uint8_t>(r, c) = static_cast<uint8_t>(30 * r + c);
  }
  return image;
}

TEST(ReadImage, TheContentDecidesTheFormatNotTheName) {
  const fs::path dir = scratch_dir("image_format");
  for (const char* ext : {"png", "tif", "exr", "pgm"}) {
    const fs::path written = dir / (std::string("a.") + ext);
    write_image(written, gradient(), ext == std::string("exr") ? ImageBits::kFloat : ImageBits::k8);
    const fs::path misnamed = dir / (std::string("misnamed_") + ext + ".jpg");
    fs::copy_file(written, misnamed);
    const cv::Mat back = read_image(misnamed);
    EXPECT_EQ(back.size(), cv::Size(8, 6)) << ext;
    cv::Mat as_8bit;
    back.convertTo(as_8bit, CV_8U);  // the float image holds the 8-bit values as written
    EXPECT_EQ(cv::norm(as_8bit, gradient(), cv::NORM_INF), 0.0) << ext;
  }
  fs::remove_all(dir);
}

// A plain PNG (8 or 16 bits, grey or RGB) is decoded by OpenCV, any other image by OpenImageIO:
// the PNG's pixels are those written (channel 0 first, not OpenCV's BGR), and those of the same
// image read back from a TIFF (OpenImageIO's reader), for every depth and channel count.
TEST(ReadImage, PlainPngsReadAsOpenImageIOReadsThem) {
  const fs::path dir = scratch_dir("image_plain_png");
  cv::RNG rng(7);
  for (const int type : {CV_8UC1, CV_16UC1, CV_8UC3, CV_16UC3}) {
    cv::Mat image(37, 53, type);
    rng.fill(image, cv::RNG::UNIFORM, 0, CV_MAT_DEPTH(type) == CV_8U ? 256 : 65536);
    const ImageBits bits = CV_MAT_DEPTH(type) == CV_8U ? ImageBits::k8 : ImageBits::k16;
    write_image(dir / "a.png", image, bits);
    write_image(dir / "a.tif", image, bits);
    const cv::Mat png = read_image(dir / "a.png"), tif = read_image(dir / "a.tif");
    ASSERT_EQ(png.type(), type);
    ASSERT_EQ(tif.type(), type);
    EXPECT_EQ(cv::norm(png, image, cv::NORM_INF), 0.0) << type;
    EXPECT_EQ(cv::norm(png, tif, cv::NORM_INF), 0.0) << type;
  }
  fs::remove_all(dir);
}

TEST(ReadImage, AFileOfNoImageFormatIsRefusedWithTheFormatsNamed) {
  const fs::path dir = scratch_dir("image_not");
  const std::string formats = "not a PNG, JPEG, OpenEXR, TIFF, BMP or PNM (P5/P6) file";
  for (const std::string& text : {std::string("GIF89a..."), std::string("hello"), std::string()}) {
    const fs::path file = dir / "x.png";
    write_file_atomic(file, text);
    EXPECT_EQ(input_error_of([&] { read_image(file); }),
              file.string() + ": cannot read image: " + formats)
        << text;
  }
  // A PNG signature on a truncated file: the PNG reader's own reason, no other reader tried.
  const fs::path truncated = dir / "t.png";
  write_file_atomic(truncated, std::string("\x89PNG\r\n\x1a\n\0\0", 10));
  const std::string error = input_error_of([&] { read_image(truncated); });
  EXPECT_EQ(error.rfind(truncated.string() + ": cannot read image: ", 0), 0u) << error;
  EXPECT_EQ(error.find(formats), std::string::npos) << error;
  fs::remove_all(dir);
}

// OpenEXR 3.1 would allocate the gigabyte that a header attribute claims before reading it (the
// image fuzz target's out-of-memory): the claim is checked against the file's length first.
TEST(ReadImage, AnExrHeaderAttributeLargerThanTheFileIsRefusedBeforeAllocation) {
  const fs::path dir = scratch_dir("image_exr");
  const fs::path file = dir / "claims.exr";
  const std::string header("\x76\x2f\x31\x01\x02\0\0\0comments\0string\0\0\0\0\x40", 28);
  write_file_atomic(file, header + "a few bytes");
  EXPECT_EQ(input_error_of([&] { read_image(file); }),
            file.string() +
                ": cannot read image: OpenEXR header attribute 'comments' (string) claims "
                "1073741824 bytes, the file has 11 left");
  // A real EXR (attributes that fit) still reads.
  write_image(dir / "ok.exr", gradient(), ImageBits::kFloat);
  EXPECT_EQ(read_image(dir / "ok.exr").size(), cv::Size(8, 6));
  fs::remove_all(dir);
}

// libpng would allocate the chunk length it reads before the chunk (the image fuzz target's
// out-of-memory): a chunk that claims more than the file holds is refused; a truncated PNG whose
// chunks fit still gets libpng's own reason.
TEST(ReadImage, APngChunkLargerThanTheFileIsRefusedBeforeAllocation) {
  const fs::path dir = scratch_dir("image_png");
  write_image(dir / "ok.png", gradient(), ImageBits::k8);
  std::string png = read_text_file(dir / "ok.png");
  const std::string ihdr_end = png.substr(0, 8 + 8 + 13 + 4);  // signature, IHDR chunk
  const fs::path file = dir / "claims.png";
  write_file_atomic(file, ihdr_end + std::string("\x6e\x61\x69\x6etEXtabc", 11));
  EXPECT_EQ(input_error_of([&] { read_image(file); }),
            file.string() +
                ": cannot read image: PNG chunk 'tEXt' claims 1851877742 bytes, the file has 3 "
                "left");
  EXPECT_EQ(read_image(dir / "ok.png").size(), cv::Size(8, 6));
  fs::remove_all(dir);
}

// Issue 22: a PNG whose data was damaged (one flipped byte in a chunk) is refused before libpng
// reads it, by the chunk's CRC, naming the chunk; the intact file still reads.
TEST(ReadImage, APngChunkWhoseCrcDoesNotMatchIsRefusedNamingTheChunk) {
  const fs::path dir = scratch_dir("image_png_crc");
  write_image(dir / "ok.png", gradient(), ImageBits::k8);
  std::string png = read_text_file(dir / "ok.png");
  png[png.find("IDAT") + 6] ^= '\x01';
  const fs::path file = dir / "damaged.png";
  write_file_atomic(file, png);
  EXPECT_EQ(input_error_of([&] { read_image(file); }),
            file.string() +
                ": cannot read image: the PNG chunk 'IDAT' is damaged (its CRC does not match its "
                "data)");
  EXPECT_EQ(read_image(dir / "ok.png").size(), cv::Size(8, 6));
  fs::remove_all(dir);
}

// Issue 22: a folder of images (calibrate --images DIR) stands for every format that a file named
// one by one would be read as.
TEST(ImageFileName, EveryFormatReadIsAnImageName) {
  for (const char* name : {"a.png", "a.jpg", "a.jpeg", "a.exr", "a.tif", "a.tiff", "a.bmp", "a.pgm",
                           "a.ppm", "a.pnm", "B.PGM", "c.Ppm"}) {
    EXPECT_TRUE(is_image_file_name(name)) << name;
  }
  for (const char* name : {"a.txt", "a.yaml", "a.gif", "png", "a.png.partial"}) {
    EXPECT_FALSE(is_image_file_name(name)) << name;
  }
}

// Issue 22: libjpeg decodes a JPEG that is cut short with grey rows and a warning only; it is
// refused, as a truncated PNG, EXR or TIFF is. A whole JPEG still reads.
TEST(ReadImage, ATruncatedJpegIsRefused) {
  const fs::path dir = scratch_dir("image_jpeg");
  cv::Mat big(64, 80, CV_8UC1);
  cv::randu(big, 0, 255);
  write_image(dir / "ok.jpg", big, ImageBits::k8);
  EXPECT_EQ(read_image(dir / "ok.jpg").size(), cv::Size(80, 64));
  const std::string whole = read_text_file(dir / "ok.jpg");
  write_file_atomic(dir / "ok_padded.jpg", whole + std::string(5, '\0'));
  EXPECT_EQ(read_image(dir / "ok_padded.jpg").size(), cv::Size(80, 64));
  const fs::path cut = dir / "cut.jpg";
  write_file_atomic(cut, whole.substr(0, whole.size() * 2 / 3));
  EXPECT_EQ(input_error_of([&] { read_image(cut); }),
            cut.string() +
                ": cannot read image: the JPEG data is cut short (no end-of-image "
                "marker)");
  fs::remove_all(dir);
}

// A JPEG whose APP13 (or APP1) segment holds no zero-terminated name is refused before
// OpenImageIO's reader compares the payload with strcmp and reads past it (scripts/fuzz.sh's image
// target under ASan's strict string checks). A named segment still reads.
TEST(ReadImage, AJpegSegmentWithoutAZeroTerminatedNameIsRefused) {
  const fs::path dir = scratch_dir("image_jpeg_app");
  cv::Mat small(16, 16, CV_8UC1);
  cv::randu(small, 0, 255);
  write_image(dir / "ok.jpg", small, ImageBits::k8);
  const std::string whole = read_text_file(dir / "ok.jpg");
  const auto with_segment = [&](char marker, const std::string& payload) {
    const auto length = static_cast<unsigned>(payload.size() + 2);
    return whole.substr(0, 2) + '\xff' + marker + static_cast<char>(length >> 8) +
           static_cast<char>(length & 0xff) + payload + whole.substr(2);
  };
  const fs::path named = dir / "named.jpg";
  write_file_atomic(named, with_segment('\xed', std::string("Photoshop 3.0\0", 14) + "8BIM"));
  EXPECT_EQ(read_image(named).size(), cv::Size(16, 16));
  for (const char marker : {'\xed', '\xe1'}) {
    const fs::path bad = dir / "unnamed.jpg";
    write_file_atomic(bad, with_segment(marker, "Photoshop " + std::string(20, '\xcf')));
    EXPECT_EQ(input_error_of([&] { read_image(bad); }),
              bad.string() + ": cannot read image: the JPEG's APP" +
                  std::to_string(static_cast<unsigned char>(marker) - 0xe0) +
                  " segment at byte 2 holds no zero-terminated name (a malformed file)");
  }
  fs::remove_all(dir);
}

// Issue 22: a PGM whose maxval is 0 (OpenImageIO divides by it) or above 65535 is refused.
TEST(ReadImage, APnmMaxvalOutsideOneTo65535IsRefused) {
  const fs::path dir = scratch_dir("image_pnm");
  const fs::path file = dir / "a.pgm";
  for (const std::string& maxval : {std::string("0"), std::string("70000")}) {
    write_file_atomic(file, "P5\n# a comment\n2 2\n" + maxval + "\n" + std::string(8, '\x10'));
    EXPECT_EQ(
        input_error_of([&] { read_image(file); }),
        file.string() + ": cannot read image: PNM maxval " + maxval + " (it must be 1 to 65535)");
  }
  write_file_atomic(file, "P5\n# a comment\n2 2\n255\n" + std::string(4, '\x10'));
  EXPECT_EQ(read_image(file).size(), cv::Size(2, 2));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace omni3d
