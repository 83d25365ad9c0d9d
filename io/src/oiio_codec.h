#pragma once
// Internal to omni3d_io: the OpenImageIO half of image_io.cpp, built as its own module
// (libomni3d_oiio.so, src/oiio_codec.cpp) and loaded with dlopen the first time a process reads
// an image that is not a plain PNG, reads an image's size, or writes an image (oiio_codec()).
//
// Why a module: OpenImageIO 2.4 as Debian builds it brings 261 shared libraries (OpenVDB,
// FFmpeg, GDAL, DCMTK, ...) into every process that links it, and the dynamic loader spends
// about 0.35 s of CPU starting such a process (`omni3d --help` measured 1.2 s wall, 0.36 s CPU;
// a test binary linking omni3d_io 0.02 s without it). Every omni3d command and every test links
// omni3d_io; most never call OpenImageIO (plain PNGs are decoded by png_decode.h).
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace omni3d::oiio {

// An image's header as the module reports it: depth is CV_8U, CV_16U or CV_32F.
struct ImageHeader {
  int width = 0, height = 0, channels = 0, depth = CV_32F;
};

// The module's functions. Each returns an empty string on success, else the error (its first
// line), and never throws.
struct Codec {
  int abi = 0;  // kAbi of the module's build; checked when it is loaded
  // Opens `file` with OpenImageIO's reader `reader` ("png", "jpeg", ...); *handle is released
  // by close_image, also after an error.
  std::string (*open_image)(const std::string& file, const std::string& reader, void** handle,
                            ImageHeader* header);
  // The first `channels` channels of the open image, as `depth`, into `data` (rows x cols).
  std::string (*read_pixels)(void* handle, int channels, int depth, void* data);
  void (*close_image)(void* handle);
  // `image` (CV_8U, CV_16U or CV_32F; 1 or 3 channels) encoded in the format `file`'s name
  // says, into *bytes; png_compression < 0 leaves the writer's default.
  std::string (*encode_image)(const std::string& file, const cv::Mat& image, int png_compression,
                              std::vector<unsigned char>* bytes);
};

constexpr int kAbi = 1;

// The module's entry point (extern "C", so that dlsym finds it by this name).
constexpr const char* kEntryPoint = "omni3d_oiio_codec";

// The loaded module's functions; loaded once per process. Throws std::runtime_error (a broken
// installation, not bad input) naming every place it looked when the module cannot be loaded.
const Codec& oiio_codec();

}  // namespace omni3d::oiio
