// libomni3d_oiio.so: OpenImageIO behind the functions of oiio_codec.h (why a module: there).
#include "oiio_codec.h"

#include <memory>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

namespace omni3d::oiio {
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

// The first line of a reader's error (OpenImageIO appends its own "PNG library error").
std::string first_line(const std::string& text) {
  const std::string line = text.substr(0, text.find('\n'));
  return line.empty() ? "unknown OpenImageIO error" : line;
}

std::string open_image(const std::string& file, const std::string& reader, void** handle,
                       ImageHeader* header) {
  *handle = nullptr;
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::create(reader);
  OIIO::ImageSpec opened;
  if (!in || !in->open(file, opened)) return first_line(in ? in->geterror() : OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  *header = {spec.width, spec.height, spec.nchannels, cv_depth_for(spec.format)};
  *handle = in.release();
  return "";
}

std::string read_pixels(void* handle, int channels, int depth, void* data) {
  auto* in = static_cast<OIIO::ImageInput*>(handle);
  if (in->read_image(0, 0, 0, channels, oiio_format_for(depth), data)) return "";
  return first_line(in->geterror());
}

void close_image(void* handle) { delete static_cast<OIIO::ImageInput*>(handle); }

std::string encode_image(const std::string& file, const cv::Mat& image, int png_compression,
                         std::vector<unsigned char>* bytes) {
  OIIO::ImageSpec spec(image.cols, image.rows, image.channels(), oiio_format_for(image.depth()));
  // A fixed date: otherwise the EXR writer stamps the current time (capDate) and equal images
  // would not give equal bytes.
  spec.attribute("DateTime", "2000:01:01 00:00:00");
  if (png_compression >= 0) spec.attribute("png:compressionLevel", std::min(png_compression, 9));
  OIIO::Filesystem::IOVecOutput encoded;
  auto writer = OIIO::ImageOutput::create(file, &encoded);
  if (!writer || !writer->supports("ioproxy") || !writer->open(file, spec) ||
      !writer->write_image(spec.format, image.data) || !writer->close()) {
    return first_line(OIIO::geterror());
  }
  *bytes = encoded.buffer();
  return "";
}

constexpr Codec kCodec{kAbi, open_image, read_pixels, close_image, encode_image};

}  // namespace
}  // namespace omni3d::oiio

extern "C" __attribute__((visibility("default"))) const omni3d::oiio::Codec* omni3d_oiio_codec() {
  return &omni3d::oiio::kCodec;
}
