#pragma once
// The pixels of a plain PNG (8 or 16 bits a sample, grey or RGB, not interlaced: renders' and most
// captures' images) decoded here rather than by libpng: its IDAT data inflated by libdeflate in
// one call (zlib's inflate, which libpng calls row by row, was a tenth of `omni3d slam`'s CPU)
// and the rows unfiltered (PNG specification, section 9). read_image (image_io.cpp) checks the
// file's chunks (lengths, CRCs, which chunks) first and hands over what it collected.
// What a user sees (issue 28's rule for code that re-implements a library; measured when it
// landed, issue 23): `omni3d slam` on the facade's 61 frames at 1024^2, 6.1 s with libpng through
// OpenCV against 5.5 s with this decoder (7.7 against 14.9 ms a 16-bit frame), about 11 % more
// frames/s; libpng (through OpenImageIO) stays the reader of every other image.
#include <cstdint>
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

namespace omni3d::png {

// The IHDR fields (PNG specification, section 11.2.2) and the IDAT chunks' data, concatenated.
struct PlainPng {
  std::uint32_t width = 0, height = 0;
  int bit_depth = 0, colour_type = 0;  // 8 or 16; 0 grey, 2 RGB
  std::string zlib_data;
};

// CV_8U or CV_16U, 1 or 3 channels (RGB order), the file's values (16-bit samples are stored
// big-endian). InputError naming `file` when the data does not inflate to exactly the rows
// IHDR claims (damaged, cut short or too long) or a row's filter type is not one of 0-4.
cv::Mat decode(const PlainPng& png, const std::filesystem::path& file);

}  // namespace omni3d::png
