// V4L2 through the kernel API (linux/videodev2.h): open, VIDIOC_S_FMT / S_PARM, mmap buffers,
// QBUF / DQBUF, STREAMON. Called through the C library's open/ioctl/mmap/poll, which is also
// where the tests' emulated device (tests/capture/v4l2_emu.cpp, LD_PRELOAD) sits.
#include "omni3d/capture/v4l2_device.h"

#include <fcntl.h>
#include <linux/videodev2.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

namespace omni3d::capture {

namespace {

int xioctl(int fd, unsigned long request, void* arg) {
  int r = 0;
  do {
    r = ::ioctl(fd, request, arg);
  } while (r < 0 && errno == EINTR);
  return r;
}

std::string fourcc_text(std::uint32_t code) {
  std::string text;
  for (int i = 0; i < 4; ++i) text += static_cast<char>((code >> (8 * i)) & 0xff);
  return text;
}

std::string open_error(int error) {
  switch (error) {
    case ENOENT:
      return "no such device";
    case EBUSY:
      return "device busy (another program is capturing from it)";
    case EACCES:
      return "permission denied (is the user in group 'video'?)";
    default:
      return std::strerror(error);
  }
}

std::string modes_text(const DeviceInfo& info) {
  std::ostringstream out;
  for (const DeviceMode& m : info.modes) {
    out << (&m == &info.modes.front() ? "" : ", ") << m.format << " " << m.width << "x" << m.height;
  }
  return info.modes.empty() ? "nothing it lists" : out.str();
}

std::vector<double> frame_rates(int fd, std::uint32_t format, int width, int height) {
  std::vector<double> rates;
  v4l2_frmivalenum interval{};
  interval.pixel_format = format;
  interval.width = static_cast<std::uint32_t>(width);
  interval.height = static_cast<std::uint32_t>(height);
  for (; xioctl(fd, VIDIOC_ENUM_FRAMEINTERVALS, &interval) == 0; ++interval.index) {
    if (interval.type != V4L2_FRMIVAL_TYPE_DISCRETE) break;
    rates.push_back(static_cast<double>(interval.discrete.denominator) /
                    std::max<std::uint32_t>(1, interval.discrete.numerator));
  }
  return rates;
}

std::vector<DeviceMode> device_modes(int fd) {
  std::vector<DeviceMode> modes;
  v4l2_fmtdesc format{};
  format.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  for (; xioctl(fd, VIDIOC_ENUM_FMT, &format) == 0; ++format.index) {
    v4l2_frmsizeenum size{};
    size.pixel_format = format.pixelformat;
    for (; xioctl(fd, VIDIOC_ENUM_FRAMESIZES, &size) == 0; ++size.index) {
      if (size.type == V4L2_FRMSIZE_TYPE_DISCRETE) {
        const int w = static_cast<int>(size.discrete.width);
        const int h = static_cast<int>(size.discrete.height);
        modes.push_back(
            {fourcc_text(format.pixelformat), w, h, frame_rates(fd, format.pixelformat, w, h)});
      } else {  // stepwise or continuous: the largest size stands for the range
        modes.push_back({fourcc_text(format.pixelformat),
                         static_cast<int>(size.stepwise.max_width),
                         static_cast<int>(size.stepwise.max_height),
                         {}});
        break;
      }
    }
  }
  return modes;
}

std::uint32_t capabilities(const v4l2_capability& cap) {
  return (cap.capabilities & V4L2_CAP_DEVICE_CAPS) ? cap.device_caps : cap.capabilities;
}

}  // namespace

const EnumNames<PixelFormat>& pixel_format_names() {
  static const EnumNames<PixelFormat> names{
      {PixelFormat::kYuyv, "YUYV"}, {PixelFormat::kMjpg, "MJPG"}, {PixelFormat::kGrey, "GREY"}};
  return names;
}

std::string format_name(PixelFormat format) { return pixel_format_names().name(format); }

PixelFormat parse_format(const std::string& name) {
  std::string upper = name;
  std::transform(upper.begin(), upper.end(), upper.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  if (std::optional<PixelFormat> f = pixel_format_names().find(upper)) return *f;
  throw std::invalid_argument(unknown_choice("format", name, pixel_format_names().names()));
}

std::uint32_t fourcc(PixelFormat format) {
  switch (format) {
    case PixelFormat::kGrey:
      return V4L2_PIX_FMT_GREY;
    case PixelFormat::kYuyv:
      return V4L2_PIX_FMT_YUYV;
    case PixelFormat::kMjpg:
      return V4L2_PIX_FMT_MJPEG;
  }
  return 0;
}

DeviceError::DeviceError(const std::string& device, const std::string& message)
    : std::runtime_error(device + ": " + message), device_(device) {}

V4l2Device::V4l2Device(std::string path, const StreamSettings& settings) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw DeviceError(path_, open_error(errno));
  try {
    v4l2_capability cap{};
    if (xioctl(fd_, VIDIOC_QUERYCAP, &cap) < 0) fail("not a V4L2 device (VIDIOC_QUERYCAP)", errno);
    card_ = reinterpret_cast<const char*>(cap.card);
    driver_ = reinterpret_cast<const char*>(cap.driver);
    const std::uint32_t caps = capabilities(cap);
    if (!(caps & V4L2_CAP_VIDEO_CAPTURE) || !(caps & V4L2_CAP_STREAMING)) {
      throw DeviceError(path_, "not a streaming video capture device (" + card_ + ")");
    }
    configure(settings);
    map_buffers(settings.buffers);
    int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    if (xioctl(fd_, VIDIOC_STREAMON, &type) < 0) fail("VIDIOC_STREAMON", errno);
    streaming_ = true;
  } catch (...) {
    release();
    throw;
  }
}

V4l2Device::~V4l2Device() { release(); }

void V4l2Device::release() {
  if (streaming_) {
    int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    xioctl(fd_, VIDIOC_STREAMOFF, &type);
    streaming_ = false;
  }
  for (const Buffer& b : buffers_) ::munmap(b.start, b.length);
  buffers_.clear();
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void V4l2Device::fail(const std::string& what, int error) const {
  if (error == ENODEV) throw DeviceError(path_, "device unplugged (" + what + ": ENODEV)");
  throw DeviceError(path_, what + ": " + std::strerror(error));
}

void V4l2Device::configure(const StreamSettings& settings) {
  const std::string wanted = format_name(settings.format) + " " + std::to_string(settings.width) +
                             "x" + std::to_string(settings.height);
  v4l2_format fmt{};
  fmt.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  fmt.fmt.pix.width = static_cast<std::uint32_t>(settings.width);
  fmt.fmt.pix.height = static_cast<std::uint32_t>(settings.height);
  fmt.fmt.pix.pixelformat = fourcc(settings.format);
  fmt.fmt.pix.field = V4L2_FIELD_ANY;
  const bool set = xioctl(fd_, VIDIOC_S_FMT, &fmt) == 0;
  if (!set && errno != EINVAL) fail("VIDIOC_S_FMT " + wanted, errno);
  if (!set || fmt.fmt.pix.pixelformat != fourcc(settings.format) ||
      static_cast<int>(fmt.fmt.pix.width) != settings.width ||
      static_cast<int>(fmt.fmt.pix.height) != settings.height) {
    DeviceInfo offered;
    offered.modes = device_modes(fd_);
    throw DeviceError(path_, "does not offer " + wanted + "; it offers " + modes_text(offered));
  }
  width_ = settings.width;
  height_ = settings.height;
  format_ = settings.format;
  const int min_line = settings.format == PixelFormat::kYuyv ? 2 * width_ : width_;
  bytes_per_line_ = std::max(min_line, static_cast<int>(fmt.fmt.pix.bytesperline));

  v4l2_streamparm parm{};
  parm.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  parm.parm.capture.timeperframe.numerator = 1000;
  parm.parm.capture.timeperframe.denominator =
      static_cast<std::uint32_t>(std::lround(settings.fps * 1000));
  if (xioctl(fd_, VIDIOC_S_PARM, &parm) == 0 && parm.parm.capture.timeperframe.numerator > 0) {
    fps_ = static_cast<double>(parm.parm.capture.timeperframe.denominator) /
           parm.parm.capture.timeperframe.numerator;
    if (std::abs(fps_ - settings.fps) > 0.01 * settings.fps) {
      std::ostringstream rates;
      for (double r : frame_rates(fd_, fourcc(settings.format), width_, height_)) rates << " " << r;
      throw DeviceError(path_, "does not offer " + std::to_string(settings.fps) + " fps at " +
                                   wanted + " (granted " + std::to_string(fps_) +
                                   "; offers:" + rates.str() + ")");
    }
  } else {
    fps_ = settings.fps;  // the driver has no frame-rate control: it runs at its own rate
  }
}

void V4l2Device::map_buffers(int count) {
  v4l2_requestbuffers request{};
  request.count = static_cast<std::uint32_t>(count);
  request.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  request.memory = V4L2_MEMORY_MMAP;
  if (xioctl(fd_, VIDIOC_REQBUFS, &request) < 0) fail("VIDIOC_REQBUFS (mmap streaming)", errno);
  if (request.count < 2) throw DeviceError(path_, "too few capture buffers");
  for (std::uint32_t i = 0; i < request.count; ++i) {
    v4l2_buffer buf{};
    buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buf.memory = V4L2_MEMORY_MMAP;
    buf.index = i;
    if (xioctl(fd_, VIDIOC_QUERYBUF, &buf) < 0) fail("VIDIOC_QUERYBUF", errno);
    void* start =
        ::mmap(nullptr, buf.length, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, buf.m.offset);
    if (start == MAP_FAILED) fail("mmap", errno);
    buffers_.push_back({start, buf.length});
    if (xioctl(fd_, VIDIOC_QBUF, &buf) < 0) fail("VIDIOC_QBUF", errno);
  }
}

cv::Mat V4l2Device::decode(const Buffer& buffer, std::size_t bytes) const {
  switch (format_) {
    case PixelFormat::kGrey:
      return cv::Mat(height_, width_, CV_8U, buffer.start, bytes_per_line_).clone();
    case PixelFormat::kYuyv: {
      cv::Mat y;
      cv::extractChannel(cv::Mat(height_, width_, CV_8UC2, buffer.start, bytes_per_line_), y, 0);
      return y;
    }
    case PixelFormat::kMjpg: {
      cv::Mat image = cv::imdecode(cv::Mat(1, static_cast<int>(bytes), CV_8U, buffer.start),
                                   cv::IMREAD_GRAYSCALE);
      if (image.rows != height_ || image.cols != width_) {
        throw DeviceError(path_, "an MJPG frame does not decode to " + std::to_string(width_) +
                                     "x" + std::to_string(height_));
      }
      return image;
    }
  }
  return {};
}

std::optional<Frame> V4l2Device::try_next() {
  v4l2_buffer buf{};
  buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  buf.memory = V4L2_MEMORY_MMAP;
  if (xioctl(fd_, VIDIOC_DQBUF, &buf) < 0) {
    if (errno == EAGAIN) return std::nullopt;
    fail("VIDIOC_DQBUF", errno);
  }
  monotonic_ = (buf.flags & V4L2_BUF_FLAG_TIMESTAMP_MASK) == V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC;
  Frame frame;
  frame.t_ns = static_cast<std::int64_t>(buf.timestamp.tv_sec) * 1'000'000'000 +
               static_cast<std::int64_t>(buf.timestamp.tv_usec) * 1000;
  frame.sequence = buf.sequence;
  const bool corrupt = (buf.flags & V4L2_BUF_FLAG_ERROR) != 0;
  if (!corrupt) frame.image = decode(buffers_.at(buf.index), buf.bytesused);
  if (xioctl(fd_, VIDIOC_QBUF, &buf) < 0) fail("VIDIOC_QBUF", errno);
  if (corrupt) return std::nullopt;  // the driver flagged it; its sequence gap counts it lost
  return frame;
}

Frame V4l2Device::next(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (std::optional<Frame> frame = try_next()) return std::move(*frame);
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      throw DeviceError(path_, "stalled: no frame for " + std::to_string(timeout.count()) + " ms");
    }
    pollfd p{fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, static_cast<int>(left.count()));
    if (r < 0 && errno != EINTR) fail("poll", errno);
  }
}

DeviceInfo query_device(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw DeviceError(path, open_error(errno));
  DeviceInfo info;
  info.path = path;
  v4l2_capability cap{};
  if (xioctl(fd, VIDIOC_QUERYCAP, &cap) < 0) {
    ::close(fd);
    throw DeviceError(path, "not a V4L2 device (VIDIOC_QUERYCAP)");
  }
  info.driver = reinterpret_cast<const char*>(cap.driver);
  info.card = reinterpret_cast<const char*>(cap.card);
  info.bus = reinterpret_cast<const char*>(cap.bus_info);
  info.can_capture = (capabilities(cap) & V4L2_CAP_VIDEO_CAPTURE) != 0;
  if (info.can_capture) info.modes = device_modes(fd);
  ::close(fd);
  return info;
}

std::vector<std::string> list_video_nodes() {
  std::vector<std::string> nodes;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/dev", error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("video", 0) == 0) nodes.push_back(entry.path().string());
  }
  std::sort(nodes.begin(), nodes.end());
  return nodes;
}

}  // namespace omni3d::capture
