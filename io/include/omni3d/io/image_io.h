#pragma once
// Image files through OpenImageIO. Images are cv::Mat in memory: CV_8U, CV_16U or CV_32F, with
// 1 or 3 channels (RGB order). Pixel values are linear; no gamma is applied on read or write.
//
//   cv::Mat img = read_image("frames/000000_low.png");           // InputError if unreadable/empty
//   write_image("out/a.png", float_img, ImageBits::k16);          // [0,1] floats -> 16-bit PNG
#include <filesystem>

#include <opencv2/core.hpp>

namespace omni3d {

enum class ImageBits { k8, k16, kFloat };
template <typename E>
class EnumNames;                                 // omni3d/io/enum_names.h
const EnumNames<ImageBits>& image_bits_names();  // "8", "16" (PNG), "float" (EXR)

// PNG, JPEG, OpenEXR, TIFF, BMP and PNM (P5/P6), told apart by the file's first bytes (not its
// name), each opened by that format's reader alone; the sizes its header claims are checked
// (docs/LIMITS.md) before anything is allocated for them.
cv::Mat read_image(const std::filesystem::path& file);
// The width and height from the file's header alone (the same checks as read_image's).
cv::Size read_image_size(const std::filesystem::path& file);
// Whether a file's name says it is one of the formats read_image reads (.png, .jpg, .jpeg, .exr,
// .tif, .tiff, .bmp, .pgm, .ppm, .pnm, any case): what a folder of images stands for.
bool is_image_file_name(const std::filesystem::path& file);
// Reads and converts to one channel of 32-bit float in [0, 1] (integer formats are scaled).
cv::Mat read_image_gray_float(const std::filesystem::path& file);
// Float input is clamped to [0, 1] and scaled for 8/16-bit; EXR keeps floats (written atomically).
// png_compression 0-9 trades size for speed (zlib level; -1: OpenImageIO's default, 6).
void write_image(const std::filesystem::path& file, const cv::Mat& image, ImageBits bits,
                 int png_compression = -1);

}  // namespace omni3d
