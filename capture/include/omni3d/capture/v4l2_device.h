#pragma once
// One V4L2 capture device through the kernel API: VIDIOC_* ioctls, mmap streaming buffers, the
// driver's CLOCK_MONOTONIC time stamps. Frames come out grey (8 bit): GREY as is, the Y plane of
// YUYV, MJPG decoded by OpenCV (libjpeg-turbo underneath).
//
//   V4l2Device camera("/dev/video0", {1280, 1024, 30, PixelFormat::kYuyv});  // DeviceError if not
//   while (auto frame = camera.next(std::chrono::milliseconds(2000))) use(frame->image,
//   frame->t_ns);
#include <chrono>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "omni3d/io/enum_names.h"

namespace omni3d::capture {

enum class PixelFormat { kGrey, kYuyv, kMjpg };
const EnumNames<PixelFormat>& pixel_format_names();  // "YUYV", "MJPG", "GREY"
std::string format_name(PixelFormat format);
// "GREY" | "YUYV" | "MJPG" (case-insensitive); std::invalid_argument otherwise.
PixelFormat parse_format(const std::string& name);
std::uint32_t fourcc(PixelFormat format);

// A device that cannot be opened, configured or read: the message names the device.
class DeviceError : public std::runtime_error {
 public:
  DeviceError(const std::string& device, const std::string& message);
  const std::string& device() const { return device_; }

 private:
  std::string device_;
};

struct StreamSettings {
  int width = 640, height = 480;
  double fps = 30;
  PixelFormat format = PixelFormat::kYuyv;
  int buffers = 16;  // mmap buffers queued to the driver (half a second at 30 fps)
};

struct Frame {
  cv::Mat image;               // CV_8U grey, owned (the driver's buffer is queued again)
  std::int64_t t_ns = 0;       // the driver's time stamp (CLOCK_MONOTONIC)
  std::uint32_t sequence = 0;  // the driver's frame counter: gaps are frames the driver dropped
};

class V4l2Device {
 public:
  // Opens, checks the capabilities, sets the format, size and frame rate (DeviceError when the
  // device does not offer them, naming what it offers), maps the buffers and starts streaming.
  V4l2Device(std::string path, const StreamSettings& settings);
  ~V4l2Device();
  V4l2Device(const V4l2Device&) = delete;
  V4l2Device& operator=(const V4l2Device&) = delete;

  int fd() const { return fd_; }
  const std::string& path() const { return path_; }
  const std::string& card() const { return card_; }
  const std::string& driver() const { return driver_; }
  double fps() const { return fps_; }  // what the driver granted
  // Whether the driver stamps with CLOCK_MONOTONIC (V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC).
  bool monotonic_timestamps() const { return monotonic_; }

  // The next frame if one is ready (the fd polled readable), nullopt if none is yet.
  // DeviceError on ENODEV (unplugged) or another failure.
  std::optional<Frame> try_next();
  // Waits up to `timeout` for a frame; DeviceError "stalled" when none comes.
  Frame next(std::chrono::milliseconds timeout);

 private:
  struct Buffer {
    void* start = nullptr;
    std::size_t length = 0;
  };
  void release();  // stop streaming, unmap, close
  void configure(const StreamSettings& settings);
  void map_buffers(int count);
  cv::Mat decode(const Buffer& buffer, std::size_t bytes) const;
  [[noreturn]] void fail(const std::string& what, int error) const;

  std::string path_, card_, driver_;
  int fd_ = -1;
  int width_ = 0, height_ = 0, bytes_per_line_ = 0;
  double fps_ = 0;
  PixelFormat format_ = PixelFormat::kGrey;
  bool monotonic_ = false, streaming_ = false;
  std::vector<Buffer> buffers_;
};

// What a device offers, for `omni3d devices`.
struct DeviceMode {
  std::string format;  // fourcc, e.g. "YUYV"
  int width = 0, height = 0;
  std::vector<double> fps;  // discrete frame rates; empty when stepwise
};
struct DeviceInfo {
  std::string path, driver, card, bus;
  bool can_capture = false;
  std::vector<DeviceMode> modes;
};
// Queries one device (VIDIOC_QUERYCAP, ENUM_FMT, ENUM_FRAMESIZES, ENUM_FRAMEINTERVALS).
DeviceInfo query_device(const std::string& path);
// The /dev/video* nodes, sorted.
std::vector<std::string> list_video_nodes();

}  // namespace omni3d::capture
