#include "omni3d/pipelines/calibrate_live.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <system_error>
#include <vector>

#include "omni3d/board/board_detect.h"
#include "omni3d/calib/calibration.h"
#include "omni3d/calib/view_coverage.h"
#include "omni3d/capture/live_source.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/output_path.h"
#include "omni3d/io/sequence.h"
#include "omni3d/pipelines/detect_images.h"

namespace omni3d::pipelines {
namespace {

using Camera = UnifiedCamera<double>;

struct KeptView {
  std::int64_t t_ns;
  cv::Mat image;
  std::vector<Eigen::Vector2d> corners_px;
};

struct Progress {
  int seen = 0;
  double xi_std = NAN, gamma_std = NAN;
  std::string calibration = "not yet";
};

void recalibrate(const std::vector<KeptView>& kept, const BoardSpec& board,
                 const Eigen::Vector2d& principal_point, Progress& progress) {
  std::vector<CalibrationView> views;
  for (const KeptView& v : kept) views.push_back({std::to_string(v.t_ns), v.corners_px});
  CalibrationOptions options;
  options.init.principal_point = principal_point;
  try {
    const CalibrationReport report = calibrate(views, board, options);
    progress.xi_std = report.std_dev[Camera::kXi];
    progress.gamma_std = std::max(report.std_dev[Camera::kGammaU], report.std_dev[Camera::kGammaV]);
    progress.calibration = report.brief();
  } catch (const EstimationError& e) {
    progress.calibration = std::string("not yet: ") + e.what();
  }
}

bool under(double value, double target) {
  return target > 0 && std::isfinite(value) && value < target;
}

void print_progress(size_t kept, const Progress& p, const ViewCoverage& coverage) {
  std::fprintf(stderr,
               "calibrate: views kept %zu / seen %d  coverage %.0f%%  std xi %.3g gamma %.3g px  "
               "(%s)\n",
               kept, p.seen, coverage.percent(), p.xi_std, p.gamma_std, p.calibration.c_str());
}

void save_views(const std::vector<KeptView>& kept, const std::filesystem::path& views_out,
                int png_compression) {
  StagingDir staging(views_out);
  {
    SequenceWriter out(staging.path(), /*stereo=*/false, png_compression);
    for (const KeptView& v : kept) {
      out.add(v.t_ns, v.image, cv::Mat(),
              v.image.depth() == CV_16U   ? ImageBits::k16
              : v.image.depth() == CV_32F ? ImageBits::kFloat
                                          : ImageBits::k8);
    }
  }
  staging.commit();
}

}  // namespace

void collect_live_views(FrameSource& source, int camera, const LiveCalibrationOptions& options,
                        const BoardSpec& board, const std::filesystem::path& views_out,
                        const std::atomic<bool>& stop) {
  BoardDetectionOptions detection;
  detection.mirror_reflection = options.mirror_reflection;
  const BoardDetector detector(board, detection);
  std::optional<ViewCoverage> coverage;
  Eigen::Vector2d principal_point = Eigen::Vector2d::Zero();
  bool have_circle = false;  // the coverage's disc and the principal point guess are the mirror's
  size_t frames = 0;         // frames searched (image_circle's index) before have_circle
  std::vector<KeptView> kept;
  Progress progress;
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  while (!stop && (options.capture.frames <= 0 || progress.seen < options.capture.frames) &&
         (options.capture.duration_s <= 0 || elapsed() < options.capture.duration_s) &&
         (options.max_views <= 0 || static_cast<int>(kept.size()) < options.max_views) &&
         !(under(progress.xi_std, options.target_xi_std) &&
           under(progress.gamma_std, options.target_gamma_std))) {
    std::optional<SourceFrame> source_frame = source.next();
    if (!source_frame) break;
    ++progress.seen;
    const cv::Mat image = camera == 0 ? source_frame->low : source_frame->high;
    if (image.empty()) continue;  // unreadable: source_frame->unreadable says why
    const BoardDetection found = detector.detect(image);
    // The frames' first circle (image_circle: the detector's, or looked for in the first frames).
    const std::optional<MirrorCircle> circle =
        have_circle ? std::nullopt : image_circle(found.circle, image, frames++, detection);
    if (!coverage || (circle && !have_circle)) {
      have_circle = circle.has_value();
      std::optional<std::pair<Eigen::Vector2d, double>> disc;
      if (circle) disc = std::pair(circle->centre, circle->radius_px);
      coverage.emplace(image.cols, image.rows, ViewCoverageOptions{}, disc);
      for (const KeptView& v : kept) coverage->keep(v.corners_px, board.cols);
      principal_point =
          circle ? circle->centre : Eigen::Vector2d((image.cols - 1) / 2.0, (image.rows - 1) / 2.0);
    }
    if (!found.found || !coverage->adds(found.corners_px, board.cols)) continue;
    coverage->keep(found.corners_px, board.cols);
    kept.push_back({source_frame->t_ns, image, found.corners_px});
    const int every = std::max(1, options.recalibrate_every);
    if (kept.size() >= 3 && (kept.size() - 3) % every == 0) {
      recalibrate(kept, board, principal_point, progress);
    }
    print_progress(kept.size(), progress, *coverage);
  }
  if (kept.empty()) {
    throw EstimationError("no board view kept in " + std::to_string(progress.seen) + " frames of " +
                          options.capture.low_device);
  }
  save_views(kept, views_out, options.capture.png_compression);
  std::fprintf(stderr, "calibrate: %zu views saved in %s\n", kept.size(), views_out.c_str());
}

std::unique_ptr<FrameSource> open_live_calibration_source(const std::string& realtime_sequence,
                                                          const capture::CaptureOptions& capture,
                                                          const std::atomic<bool>& stop) {
  if (!realtime_sequence.empty()) {
    return std::make_unique<SequenceSource>(
        read_sequence(realtime_sequence), 0,
        std::make_unique<RealtimePacer>(steady_clock(), LateFrames::kDrop, &stop));
  }
  return std::make_unique<capture::LiveCameraSource>(capture.low_device, capture.stream,
                                                     capture.stall_ms);
}

LiveViews::LiveViews(const std::string& views_out)
    : path_(views_out.empty() ? std::filesystem::temp_directory_path() /
                                    ("omni3d_live_views_" + std::to_string(::getpid()))
                              : std::filesystem::path(views_out)),
      temporary_(views_out.empty()) {
  if (!temporary_) check_output_folder(path_, "--views-out");
}

LiveViews::~LiveViews() {
  std::error_code ignored;
  if (temporary_ && saved_) std::filesystem::remove_all(path_, ignored);
}

void LiveViews::collect(FrameSource& source, int camera, const LiveCalibrationOptions& options,
                        const BoardSpec& board, const std::atomic<bool>& stop) {
  collect_live_views(source, camera, options, board, path_, stop);
  saved_ = true;
}

void LiveViews::remove() {
  if (!temporary_) return;
  std::filesystem::remove_all(path_);
  saved_ = false;
}

}  // namespace omni3d::pipelines
