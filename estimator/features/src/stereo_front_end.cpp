#include "omni3d/features/stereo_front_end.h"

#include <mutex>
#include <optional>
#include <thread>
#if __has_include(<malloc.h>)
#include <malloc.h>
#endif

#include "omni3d/image/mirror_circle.h"
#include "omni3d/io/stopwatch.h"

namespace omni3d {
namespace {

cv::Mat usable_mask(const cv::Mat& mask, const cv::Mat& image) {
  return mask.size() == image.size() ? mask : cv::Mat();
}

}  // namespace

void keep_freed_memory_for_reuse() {
  static std::once_flag once;
  std::call_once(once, [] {
#if defined(__GLIBC__) && defined(M_TOP_PAD)
    // 32 MiB is the largest threshold glibc accepts (half its heap size): every pyramid level
    // below it comes from the heap; the heap's top is given back only beyond 512 MiB, and grows
    // by 64 MiB at a time.
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
    mallopt(M_TOP_PAD, 64 << 20);
#endif
  });
}

StereoFrontEnd::StereoFrontEnd(const UnifiedCamera<double>& low, const UnifiedCamera<double>& high,
                               const FeatureOptions& options, cv::Mat mask_low, cv::Mat mask_high)
    : low_(low), high_(high), detector_(options), mask_low_(mask_low), mask_high_(mask_high) {}

FrameFeatures StereoFrontEnd::features(const cv::Mat& low, const cv::Mat& high, Timing* timing,
                                       bool two_threads) const {
  Stopwatch watch;
  const cv::Mat gray_low = to_gray8(low), gray_high = to_gray8(high);
  if (timing) timing->convert_s = watch.lap();
  FrameFeatures f;
  const auto detect_high = [&] {
    f.high = detector_.detect(gray_high, usable_mask(mask_high_, gray_high), high_);
  };
  std::optional<std::thread> high_thread;
  if (two_threads) high_thread.emplace(detect_high);
  f.low = detector_.detect(gray_low, usable_mask(mask_low_, gray_low), low_);
  if (high_thread) {
    high_thread->join();
  } else {
    detect_high();
  }
  if (timing) timing->detect_s = watch.lap();
  return f;
}

cv::Mat mirror_circle_mask(const cv::Mat& image, double margin_px) {
  if (image.empty()) return cv::Mat();
  const std::optional<MirrorCircle> circle = find_mirror_circle(to_gray_float(image));
  if (!circle) return cv::Mat();
  return disc_mask(image.cols, image.rows, circle->centre, circle->radius_px - margin_px);
}

}  // namespace omni3d
