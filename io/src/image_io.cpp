#include "omni3d/io/image_io.h"

#include <algorithm>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <opencv2/core.hpp>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/limits.h"

namespace omni3d {
namespace fs = std::filesystem;

namespace {

int cv_depth_for(const OIIO::TypeDesc& format) {
  if (format == OIIO::TypeDesc::UINT8) return CV_8U;
  if (format == OIIO::TypeDesc::UINT16) return CV_16U;
  return CV_32F;
}

OIIO::TypeDesc oiio_format_for(int depth) {
  if (depth == CV_8U) return OIIO::TypeDesc::UINT8;
  if (depth == CV_16U) return OIIO::TypeDesc::UINT16;
  return OIIO::TypeDesc::FLOAT;
}

}  // namespace

cv::Mat read_image(const fs::path& file) {
  check_input_file(file, limits::kMaxImageFileBytes);
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) {
    throw InputError(file.string(), 0, "", "cannot read image: " + OIIO::geterror());
  }
  const OIIO::ImageSpec& spec = in->spec();
  // From the header, before anything is allocated for the pixels.
  check_image_size(spec.width, spec.height, file.string(), 0, "image size");
  const int channels = spec.nchannels >= 3 ? 3 : 1;
  const int depth = cv_depth_for(spec.format);
  cv::Mat image(spec.height, spec.width, CV_MAKETYPE(depth, channels));
  if (!in->read_image(0, 0, 0, channels, oiio_format_for(depth), image.data)) {
    throw InputError(file.string(), 0, "", "cannot decode image: " + in->geterror());
  }
  return image;
}

cv::Mat read_image_gray_float(const fs::path& file) {
  cv::Mat image = read_image(file);
  double scale = image.depth() == CV_8U ? 1.0 / 255.0 : image.depth() == CV_16U ? 1.0 / 65535.0 : 1;
  cv::Mat as_float;
  image.convertTo(as_float, CV_32F, scale);
  if (as_float.channels() == 1) return as_float;
  cv::Mat gray(as_float.rows, as_float.cols, CV_32F);
  cv::transform(as_float, gray, cv::Matx13f(0.2126f, 0.7152f, 0.0722f));  // linear Rec.709 luma
  return gray;
}

void write_image(const fs::path& file, const cv::Mat& image, ImageBits bits, int png_compression) {
  if (image.empty()) throw InputError(file.string(), 0, "", "refusing to write an empty image");
  cv::Mat out;
  if (bits == ImageBits::kFloat) {
    image.convertTo(out, CV_32F);
  } else {
    const double full = bits == ImageBits::k8 ? 255.0 : 65535.0;
    const double scale = image.depth() == CV_32F || image.depth() == CV_64F ? full : 1.0;
    image.convertTo(out, bits == ImageBits::k8 ? CV_8U : CV_16U, scale);  // saturates = clamps
  }
  OIIO::ImageSpec spec(out.cols, out.rows, out.channels(), oiio_format_for(out.depth()));
  // A fixed date: otherwise the EXR writer stamps the current time (capDate) and equal images
  // would not give equal bytes.
  spec.attribute("DateTime", "2000:01:01 00:00:00");
  if (png_compression >= 0) spec.attribute("png:compressionLevel", std::min(png_compression, 9));
  // Encoded in memory, then written by write_file_atomic: one place writes files and reports
  // their errors in words (a full disk, a read-only folder).
  OIIO::Filesystem::IOVecOutput encoded;
  auto writer = OIIO::ImageOutput::create(file.string(), &encoded);
  if (!writer || !writer->supports("ioproxy") || !writer->open(file.string(), spec) ||
      !writer->write_image(spec.format, out.data) || !writer->close()) {
    throw InputError(file.string(), 0, "", "cannot encode image: " + OIIO::geterror());
  }
  const std::vector<unsigned char>& bytes = encoded.buffer();
  write_file_atomic(file,
                    std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace omni3d
