// An emulated V4L2 capture device, LD_PRELOADed under the real code path: it overrides open,
// openat, close, ioctl, mmap, munmap and poll for the paths /dev/video-emu<N> and passes every
// other call to the C library. It serves frames at the frame rate set with VIDIOC_S_PARM, stamped
// with CLOCK_MONOTONIC on a grid of the frame period (plus an offset), and drops frames the way a
// driver does when no buffer is queued. Configured by environment variables (N = 0, 1, ...):
//
//   OMNI3D_EMU<N>_FRAMES=DIR     PNG images served in order (names sorted numerically), looping;
//                                 the device then offers their size only. Otherwise synthetic
//                                 frames: pixel (x, y) of frame k is (k + x + 2y) mod 256, 32
//                                 a cycle. Frame k of the cycle is shown at the k-th tick of the
//                                 frame period on CLOCK_MONOTONIC, whatever the device.
//   OMNI3D_EMU_FROM_START=1      the cycle starts at the first tick of the latest STREAMON of the
//                                 process (every device alike): a capture, which pairs frames
//                                 from when both of its devices stream, starts at frame 0.
//   OMNI3D_EMU_SIZES=WxH,...     sizes offered (default 640x480,1280x1024)
//   OMNI3D_EMU_FPS=30,15         frame rates offered (default 30,15)
//   OMNI3D_EMU<N>_OFFSET_US=U    time stamp offset from the frame grid (a skew between devices)
//   OMNI3D_EMU<N>_FAIL=busy | einval | enodev@K | stall@K
//       busy: open fails with EBUSY; einval: VIDIOC_S_FMT fails with EINVAL; enodev@K: after K
//       frames every call fails with ENODEV and poll reports POLLERR (unplugged); stall@K: after K
//       frames no frame comes any more.
#include <dlfcn.h>
#include <fcntl.h>
#include <linux/videodev2.h>
#include <poll.h>
#include <sys/mman.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdarg>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

namespace {

template <typename F>
F real(const char* name) {
  return reinterpret_cast<F>(::dlsym(RTLD_NEXT, name));
}

std::int64_t now_ns() {
  timespec t{};
  ::clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

std::string env(const std::string& name, const std::string& fallback = "") {
  const char* value = std::getenv(name.c_str());
  return value ? value : fallback;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = std::min(text.find(separator, start), text.size());
    if (end > start) parts.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return parts;
}

struct Size {
  std::uint32_t width, height;
};

struct Buffer {
  void* start = nullptr;
  std::size_t length = 0;
  std::uint32_t bytesused = 0;
  std::int64_t t_ns = 0;
  std::uint32_t sequence = 0;
};

const std::uint32_t kFormats[] = {V4L2_PIX_FMT_GREY, V4L2_PIX_FMT_YUYV, V4L2_PIX_FMT_MJPEG};

struct Device {
  int index = 0;
  std::vector<Size> sizes;
  std::vector<std::uint32_t> rates;
  std::vector<cv::Mat> source;  // grey frames from OMNI3D_EMU<N>_FRAMES, or empty: synthetic
  std::string fail;
  long fail_after = -1;
  std::int64_t offset_ns = 0;

  std::uint32_t format = V4L2_PIX_FMT_GREY;
  Size size{640, 480};
  std::uint32_t fps = 30;
  std::vector<Buffer> buffers;
  std::vector<std::vector<unsigned char>> encoded;  // a cycle of frames in `format`
  std::deque<std::uint32_t> queued, done;
  bool streaming = false;
  std::int64_t t0 = 0;
  long next_frame = 0, delivered = 0;

  bool unplugged() const { return fail == "enodev" && delivered >= fail_after; }
  bool stalled() const { return fail == "stall" && delivered >= fail_after; }
  std::int64_t period() const { return 1'000'000'000 / fps; }
  std::int64_t due(long k) const { return t0 + k * period(); }
};

std::mutex g_mutex;
std::map<int, std::unique_ptr<Device>> g_devices;  // by fd
// With OMNI3D_EMU_FROM_START: the first grid time of the latest STREAMON, frame 0 of every cycle.
std::int64_t g_cycle_start_ns = -1;

int emulated_index(const char* path) {
  const char* prefix = "/dev/video-emu";
  if (!path || std::strncmp(path, prefix, std::strlen(prefix)) != 0) return -1;
  return std::atoi(path + std::strlen(prefix));
}

std::vector<cv::Mat> load_frames(const std::string& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".png") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) {
    const std::string x = a.stem().string(), y = b.stem().string();
    return x.size() != y.size() ? x.size() < y.size() : x < y;
  });
  std::vector<cv::Mat> frames;
  for (const auto& f : files) frames.push_back(cv::imread(f.string(), cv::IMREAD_GRAYSCALE));
  return frames;
}

std::unique_ptr<Device> make_device(int index) {
  auto d = std::make_unique<Device>();
  d->index = index;
  const std::string n = "OMNI3D_EMU" + std::to_string(index) + "_";
  const std::vector<std::string> fail = split(env(n + "FAIL"), '@');
  if (!fail.empty()) d->fail = fail[0];
  if (fail.size() > 1) d->fail_after = std::atol(fail[1].c_str());
  d->offset_ns = std::atoll(env(n + "OFFSET_US", "0").c_str()) * 1000;
  if (const std::string dir = env(n + "FRAMES"); !dir.empty()) d->source = load_frames(dir);
  if (!d->source.empty()) {
    d->sizes.push_back({static_cast<std::uint32_t>(d->source[0].cols),
                        static_cast<std::uint32_t>(d->source[0].rows)});
  } else {
    for (const std::string& s : split(env("OMNI3D_EMU_SIZES", "640x480,1280x1024"), ',')) {
      const std::vector<std::string> wh = split(s, 'x');
      if (wh.size() == 2)
        d->sizes.push_back({static_cast<std::uint32_t>(std::atoi(wh[0].c_str())),
                            static_cast<std::uint32_t>(std::atoi(wh[1].c_str()))});
    }
  }
  for (const std::string& r : split(env("OMNI3D_EMU_FPS", "30,15"), ',')) {
    d->rates.push_back(static_cast<std::uint32_t>(std::atoi(r.c_str())));
  }
  d->size = d->sizes.at(0);
  d->fps = d->rates.at(0);
  return d;
}

cv::Mat grey_frame(const Device& d, long k) {
  if (!d.source.empty()) return d.source[static_cast<size_t>(k) % d.source.size()];
  cv::Mat image(static_cast<int>(d.size.height), static_cast<int>(d.size.width), CV_8U);
  for (int y = 0; y < image.rows; ++y) {
    auto* row = image.ptr<std::uint8_t>(y);
    for (int x = 0; x < image.cols; ++x) row[x] = static_cast<std::uint8_t>((k + x + 2 * y) & 255);
  }
  return image;
}

std::vector<unsigned char> encode(const Device& d, const cv::Mat& grey) {
  if (d.format == V4L2_PIX_FMT_MJPEG) {
    std::vector<unsigned char> jpeg;
    cv::imencode(".jpg", grey, jpeg, {cv::IMWRITE_JPEG_QUALITY, 95});
    return jpeg;
  }
  if (d.format == V4L2_PIX_FMT_YUYV) {
    std::vector<unsigned char> yuyv(grey.total() * 2, 128);
    for (size_t i = 0; i < grey.total(); ++i) yuyv[2 * i] = grey.data[i];
    return yuyv;
  }
  return std::vector<unsigned char>(grey.data, grey.data + grey.total());
}

// The frames of one cycle, encoded once at STREAMON (the emulator's own cost stays out of the
// capture's frame loop, as a real camera's does): the source, or 32 synthetic frames.
void prepare_frames(Device& d) {
  d.encoded.clear();
  const size_t count = d.source.empty() ? 32 : d.source.size();
  for (size_t k = 0; k < count; ++k)
    d.encoded.push_back(encode(d, grey_frame(d, static_cast<long>(k))));
}

// Delivers every frame due by `now` into a queued buffer, or drops it when none is queued.
void advance(Device& d, std::int64_t now) {
  if (!d.streaming) return;
  while (d.due(d.next_frame) <= now && !d.stalled() && !d.unplugged()) {
    const long k = d.next_frame++;
    if (d.queued.empty()) continue;  // no buffer: the driver drops the frame
    Buffer& b = d.buffers[d.queued.front()];
    // Which frame of the cycle is shown follows the clock, not the device: two devices show the
    // same source frame at the same time, like two cameras filming one scene.
    const std::int64_t start = g_cycle_start_ns < 0 ? 0 : g_cycle_start_ns / d.period();
    const std::int64_t tick = (d.t0 - d.offset_ns) / d.period() + k - start;
    const std::vector<unsigned char>& frame =
        d.encoded[static_cast<size_t>(tick) % d.encoded.size()];
    std::memcpy(b.start, frame.data(), std::min(frame.size(), b.length));
    b.bytesused = static_cast<std::uint32_t>(std::min(frame.size(), b.length));
    b.t_ns = d.due(k);
    b.sequence = static_cast<std::uint32_t>(k);
    d.done.push_back(d.queued.front());
    d.queued.pop_front();
    ++d.delivered;
  }
}

void fill_format(const Device& d, v4l2_format* f) {
  f->fmt.pix.width = d.size.width;
  f->fmt.pix.height = d.size.height;
  f->fmt.pix.pixelformat = d.format;
  f->fmt.pix.field = V4L2_FIELD_NONE;
  f->fmt.pix.bytesperline = d.format == V4L2_PIX_FMT_YUYV   ? 2 * d.size.width
                            : d.format == V4L2_PIX_FMT_GREY ? d.size.width
                                                            : 0;
  f->fmt.pix.sizeimage = 2 * d.size.width * d.size.height;
}

int set_format(Device& d, v4l2_format* f) {
  if (d.fail == "einval") return EINVAL;
  // As drivers do: an unsupported format or size is changed to one that is supported.
  const std::uint32_t* known =
      std::find(std::begin(kFormats), std::end(kFormats), f->fmt.pix.pixelformat);
  d.format = known != std::end(kFormats) ? *known : kFormats[0];
  d.size = d.sizes[0];
  for (const Size& s : d.sizes) {
    if (s.width == f->fmt.pix.width && s.height == f->fmt.pix.height) d.size = s;
  }
  fill_format(d, f);
  return 0;
}

int set_parm(Device& d, v4l2_streamparm* p) {
  const v4l2_fract t = p->parm.capture.timeperframe;
  const double wanted = t.numerator ? static_cast<double>(t.denominator) / t.numerator : d.fps;
  d.fps = d.rates[0];
  for (std::uint32_t r : d.rates) {
    if (std::abs(r - wanted) < std::abs(d.fps - wanted)) d.fps = r;
  }
  p->parm.capture.capability = V4L2_CAP_TIMEPERFRAME;
  p->parm.capture.timeperframe = {1, d.fps};
  return 0;
}

int request_buffers(Device& d, v4l2_requestbuffers* r) {
  if (r->memory != V4L2_MEMORY_MMAP) return EINVAL;
  d.buffers.assign(std::min<std::uint32_t>(r->count, 32), Buffer{});
  const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  const std::size_t length = (2 * d.size.width * d.size.height + page - 1) / page * page;
  for (Buffer& b : d.buffers) b.length = length;
  r->count = static_cast<std::uint32_t>(d.buffers.size());
  return 0;
}

int fill_buffer(const Device& d, v4l2_buffer* b) {
  if (b->index >= d.buffers.size()) return EINVAL;
  const Buffer& buffer = d.buffers[b->index];
  b->length = static_cast<std::uint32_t>(buffer.length);
  b->m.offset = static_cast<std::uint32_t>(b->index * buffer.length);
  b->bytesused = buffer.bytesused;
  b->sequence = buffer.sequence;
  b->timestamp.tv_sec = buffer.t_ns / 1'000'000'000;
  b->timestamp.tv_usec = (buffer.t_ns % 1'000'000'000) / 1000;
  b->flags = V4L2_BUF_FLAG_MAPPED | V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC;
  return 0;
}

int stream_on(Device& d) {
  prepare_frames(d);
  const std::int64_t p = d.period();
  d.t0 = (now_ns() / p + 1) * p + d.offset_ns;  // the grid of the frame period: a fixed skew
  if (env("OMNI3D_EMU_FROM_START") == "1") g_cycle_start_ns = d.t0 - d.offset_ns;
  d.next_frame = 0;
  d.streaming = true;
  return 0;
}

int enumerate(const Device& d, unsigned long request, void* arg) {
  switch (request) {
    case VIDIOC_ENUM_FMT: {
      auto* f = static_cast<v4l2_fmtdesc*>(arg);
      if (f->index >= std::size(kFormats)) return EINVAL;
      f->pixelformat = kFormats[f->index];
      f->flags = f->pixelformat == V4L2_PIX_FMT_MJPEG ? V4L2_FMT_FLAG_COMPRESSED : 0;
      std::snprintf(reinterpret_cast<char*>(f->description), sizeof(f->description), "emulated");
      return 0;
    }
    case VIDIOC_ENUM_FRAMESIZES: {
      auto* s = static_cast<v4l2_frmsizeenum*>(arg);
      if (s->index >= d.sizes.size()) return EINVAL;
      s->type = V4L2_FRMSIZE_TYPE_DISCRETE;
      s->discrete = {d.sizes[s->index].width, d.sizes[s->index].height};
      return 0;
    }
    case VIDIOC_ENUM_FRAMEINTERVALS: {
      auto* i = static_cast<v4l2_frmivalenum*>(arg);
      if (i->index >= d.rates.size()) return EINVAL;
      i->type = V4L2_FRMIVAL_TYPE_DISCRETE;
      i->discrete = {1, d.rates[i->index]};
      return 0;
    }
  }
  return ENOTTY;
}

// The ioctl of an emulated device: 0 or an errno.
int emulate(Device& d, unsigned long request, void* arg) {
  advance(d, now_ns());
  if (d.unplugged()) return ENODEV;
  switch (request) {
    case VIDIOC_QUERYCAP: {
      auto* cap = static_cast<v4l2_capability*>(arg);
      *cap = {};
      std::snprintf(reinterpret_cast<char*>(cap->driver), sizeof(cap->driver), "omni3d-emu");
      std::snprintf(reinterpret_cast<char*>(cap->card), sizeof(cap->card), "Emulated camera %d",
                    d.index);
      std::snprintf(reinterpret_cast<char*>(cap->bus_info), sizeof(cap->bus_info), "emu:%d",
                    d.index);
      cap->device_caps = V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_STREAMING;
      cap->capabilities = cap->device_caps | V4L2_CAP_DEVICE_CAPS;
      return 0;
    }
    case VIDIOC_G_FMT:
      fill_format(d, static_cast<v4l2_format*>(arg));
      return 0;
    case VIDIOC_S_FMT:
      return d.streaming ? EBUSY : set_format(d, static_cast<v4l2_format*>(arg));
    case VIDIOC_S_PARM:
      return set_parm(d, static_cast<v4l2_streamparm*>(arg));
    case VIDIOC_REQBUFS:
      return request_buffers(d, static_cast<v4l2_requestbuffers*>(arg));
    case VIDIOC_QUERYBUF:
      return fill_buffer(d, static_cast<v4l2_buffer*>(arg));
    case VIDIOC_QBUF: {
      const auto* b = static_cast<v4l2_buffer*>(arg);
      if (b->index >= d.buffers.size()) return EINVAL;
      d.queued.push_back(b->index);
      return 0;
    }
    case VIDIOC_DQBUF: {
      auto* b = static_cast<v4l2_buffer*>(arg);
      if (d.done.empty()) return EAGAIN;
      b->index = d.done.front();
      d.done.pop_front();
      return fill_buffer(d, b);
    }
    case VIDIOC_STREAMON:
      return stream_on(d);
    case VIDIOC_STREAMOFF:
      d.streaming = false;
      d.queued.clear();
      d.done.clear();
      return 0;
  }
  return enumerate(d, request, arg);
}

Device* find(int fd) {
  const auto it = g_devices.find(fd);
  return it == g_devices.end() ? nullptr : it->second.get();
}

int open_emulated(int index) {
  std::unique_ptr<Device> d = make_device(index);
  if (d->fail == "busy") {
    errno = EBUSY;
    return -1;
  }
  using OpenFn = int (*)(const char*, int, ...);
  const int fd = real<OpenFn>("open")("/dev/null", O_RDWR | O_CLOEXEC);
  if (fd >= 0) g_devices[fd] = std::move(d);
  return fd;
}

// Readiness of the polled fds now: emulated ones from their queues, others through real poll.
int ready_now(pollfd* fds, nfds_t n) {
  using PollFn = int (*)(pollfd*, nfds_t, int);
  int ready = 0;
  for (nfds_t i = 0; i < n; ++i) {
    fds[i].revents = 0;
    if (Device* d = find(fds[i].fd)) {
      advance(*d, now_ns());
      if (d->unplugged())
        fds[i].revents = POLLERR | POLLHUP;
      else if (!d->done.empty())
        fds[i].revents = static_cast<short>(fds[i].events & POLLIN);
    } else if (fds[i].fd >= 0) {
      real<PollFn>("poll")(&fds[i], 1, 0);
    }
    ready += fds[i].revents != 0;
  }
  return ready;
}

// When the next emulated frame is due (or in 5 ms when other fds are polled too).
std::int64_t next_event(pollfd* fds, nfds_t n, std::int64_t now) {
  std::int64_t next = now + 5'000'000;
  bool only_emulated = true;
  for (nfds_t i = 0; i < n; ++i) {
    Device* d = find(fds[i].fd);
    only_emulated = only_emulated && (d || fds[i].fd < 0);
    if (d && d->streaming && !d->queued.empty() && !d->stalled()) {
      next = std::min(next, d->due(d->next_frame));
    }
  }
  return only_emulated ? std::min(next, now + 50'000'000) : next;
}

int emulated_poll(pollfd* fds, nfds_t n, int timeout_ms) {
  const std::int64_t deadline = timeout_ms < 0 ? INT64_MAX : now_ns() + timeout_ms * 1'000'000LL;
  for (;;) {
    std::unique_lock<std::mutex> lock(g_mutex);
    if (const int ready = ready_now(fds, n); ready > 0) return ready;
    const std::int64_t now = now_ns();
    if (now >= deadline) return 0;
    const std::int64_t wake = std::min(deadline, next_event(fds, n, now));
    lock.unlock();
    const timespec sleep{static_cast<time_t>((wake - now) / 1'000'000'000),
                         static_cast<long>((wake - now) % 1'000'000'000)};
    if (::nanosleep(&sleep, nullptr) != 0 && errno == EINTR) return -1;  // a signal, as poll does
  }
}

bool any_emulated(pollfd* fds, nfds_t n) {
  for (nfds_t i = 0; i < n; ++i) {
    if (find(fds[i].fd)) return true;
  }
  return false;
}

}  // namespace

extern "C" {

int open(const char* path, int flags, ...) {
  va_list args;
  va_start(args, flags);
  const mode_t mode = (flags & O_CREAT) ? va_arg(args, mode_t) : 0;
  va_end(args);
  if (const int index = emulated_index(path); index >= 0) {
    std::lock_guard<std::mutex> lock(g_mutex);
    return open_emulated(index);
  }
  using OpenFn = int (*)(const char*, int, ...);
  static const OpenFn next = real<OpenFn>("open");
  return next(path, flags, mode);
}

int open64(const char* path, int flags, ...) {
  va_list args;
  va_start(args, flags);
  const mode_t mode = (flags & O_CREAT) ? va_arg(args, mode_t) : 0;
  va_end(args);
  if (emulated_index(path) >= 0) return open(path, flags);
  using OpenFn = int (*)(const char*, int, ...);
  static const OpenFn next = real<OpenFn>("open64");
  return next(path, flags, mode);
}

int openat(int dirfd, const char* path, int flags, ...) {
  va_list args;
  va_start(args, flags);
  const mode_t mode = (flags & O_CREAT) ? va_arg(args, mode_t) : 0;
  va_end(args);
  if (emulated_index(path) >= 0) return open(path, flags);
  using OpenAtFn = int (*)(int, const char*, int, ...);
  static const OpenAtFn next = real<OpenAtFn>("openat");
  return next(dirfd, path, flags, mode);
}

int close(int fd) {
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    g_devices.erase(fd);
  }
  using CloseFn = int (*)(int);
  static const CloseFn next = real<CloseFn>("close");
  return next(fd);
}

int ioctl(int fd, unsigned long request, ...) {
  va_list args;
  va_start(args, request);
  void* arg = va_arg(args, void*);
  va_end(args);
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    if (Device* d = find(fd)) {
      const int error = emulate(*d, request, arg);
      if (error == 0) return 0;
      errno = error;
      return -1;
    }
  }
  using IoctlFn = int (*)(int, unsigned long, ...);
  static const IoctlFn next = real<IoctlFn>("ioctl");
  return next(fd, request, arg);
}

void* mmap(void* addr, size_t length, int prot, int flags, int fd, off_t offset) {
  using MmapFn = void* (*)(void*, size_t, int, int, int, off_t);
  static const MmapFn next = real<MmapFn>("mmap");
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    if (Device* d = find(fd)) {
      if (d->buffers.empty() || offset % d->buffers[0].length != 0) {
        errno = EINVAL;
        return MAP_FAILED;
      }
      Buffer& b = d->buffers.at(static_cast<size_t>(offset) / d->buffers[0].length);
      b.start = next(nullptr, length, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      return b.start;
    }
  }
  return next(addr, length, prot, flags, fd, offset);
}

void* mmap64(void* addr, size_t length, int prot, int flags, int fd, off_t offset) {
  return mmap(addr, length, prot, flags, fd, offset);
}

int poll(pollfd* fds, nfds_t n, int timeout_ms) {
  bool emulated = false;
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    emulated = any_emulated(fds, n);
  }
  if (emulated) return emulated_poll(fds, n, timeout_ms);
  using PollFn = int (*)(pollfd*, nfds_t, int);
  static const PollFn next = real<PollFn>("poll");
  return next(fds, n, timeout_ms);
}

int __poll_chk(pollfd* fds, nfds_t n, int timeout_ms, size_t) { return poll(fds, n, timeout_ms); }

}  // extern "C"
