#pragma once
// Features of a stereo frame: both images converted to 8-bit grey, masked to their mirror disc,
// detected in parallel (one thread per sensor) or in turn, and lifted with each sensor's
// calibration.
//
//   StereoFrontEnd front(rig.low, rig.high, FeatureOptions{}, mask_low, mask_high);
//   StereoFrontEnd::Timing timing;
//   FrameFeatures f = front.features(read_image(low_png), read_image(high_png), &timing);
#include "omni3d/features/features.h"

namespace omni3d {

// Keeps the memory that the process frees for its next allocations instead of handing it back to
// the kernel (glibc's mallopt: large blocks from the heap, trimmed only above 512 MiB). SIFT
// allocates and frees its pyramids, tens of MB, on every image; with glibc's defaults each
// frame faults them in again page by page, which on this VM cost about a fifth of the front
// end's CPU. A process-wide setting, so no library call makes it: the application calls it at its
// start (apps/main.cpp; the benchmarks before their first frame). The results are the same bytes
// with or without it. Calls after the first do nothing.
void keep_freed_memory_for_reuse();

class StereoFrontEnd {
 public:
  StereoFrontEnd(const UnifiedCamera<double>& low, const UnifiedCamera<double>& high,
                 const FeatureOptions& options, cv::Mat mask_low, cv::Mat mask_high);

  struct Timing {
    double convert_s = 0, detect_s = 0;  // wall clock of the frame's two images
  };
  // Images as read_image() returns them; a mask that is empty or of another size than its image
  // is ignored. two_threads = false: the two images one after the other on this thread (the same
  // features).
  FrameFeatures features(const cv::Mat& low, const cv::Mat& high, Timing* timing = nullptr,
                         bool two_threads = true) const;
  const FeatureDetector& detector() const { return detector_; }

 private:
  UnifiedCamera<double> low_, high_;
  FeatureDetector detector_;
  cv::Mat mask_low_, mask_high_;
};

// The mask of a sensor (255 inside the disc): the mirror's border circle found in `image`
// (find_mirror_circle) shrunk by `margin_px`, else (or for an empty image) no mask. A render's
// mask file is read instead by pipelines::mirror_mask (pipelines/slam.h).
cv::Mat mirror_circle_mask(const cv::Mat& image, double margin_px = 4.0);

}  // namespace omni3d
