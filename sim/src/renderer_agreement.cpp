#include "omni3d/sim/renderer_agreement.h"

#include <cmath>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"
#include "omni3d/io/stopwatch.h"
#include "omni3d/sim/render.h"

namespace omni3d::sim {
namespace {

cv::Mat clamped(const cv::Mat& image) {
  cv::Mat out;
  cv::min(cv::max(image, 0.0), 1.0, out);
  return out;
}

void compare_pixels(const cv::Mat& ours, const cv::Mat& theirs, const cv::Mat& mask,
                    AgreementReport* report) {
  double sum_sq = 0.0, worst = 0.0;
  int count = 0;
  for (int v = 0; v < ours.rows; ++v) {
    for (int u = 0; u < ours.cols; ++u) {
      if (mask.at<unsigned char>(v, u) == 0) continue;
      const double d = ours.at<float>(v, u) - theirs.at<float>(v, u);
      sum_sq += d * d;
      worst = std::max(worst, std::abs(d));
      ++count;
    }
  }
  report->disc_pixels = count;
  const double mse = count > 0 ? sum_sq / count : 0.0;
  report->rms_difference = std::sqrt(mse);
  report->max_abs_difference = worst;
  // Identical images have an infinite PSNR; report the value of a 1e-12 error instead.
  report->psnr_db = 10.0 * std::log10(1.0 / std::max(mse, 1e-12));
}

// Refines the visible true corners in both images and compares the results.
void compare_corners(const cv::Mat& ours, const cv::Mat& theirs, const SensorFrameTruth& truth,
                     const AgreementOptions& options, AgreementReport* report) {
  std::vector<cv::Point2f> truth_pixels, start;
  for (const BoardSightTruth& board : truth.boards) {
    for (const CornerTruth& corner : board.corners) {
      if (corner.visible) {
        truth_pixels.emplace_back(static_cast<float>(corner.pixel.x()),
                                  static_cast<float>(corner.pixel.y()));
        start.emplace_back(
            static_cast<float>(corner.pixel.x() + options.corner_start_offset_px.x()),
            static_cast<float>(corner.pixel.y() + options.corner_start_offset_px.y()));
      }
    }
  }
  if (start.empty()) return;
  const cv::Size window(options.corner_half_window, options.corner_half_window);
  const cv::TermCriteria criteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4);
  std::vector<cv::Point2f> a = start, b = start;
  cv::cornerSubPix(ours, a, window, cv::Size(-1, -1), criteria);
  cv::cornerSubPix(theirs, b, window, cv::Size(-1, -1), criteria);
  double sum_ab = 0, sum_a = 0, sum_b = 0;
  for (size_t i = 0; i < start.size(); ++i) {
    const double da = cv::norm(a[i] - truth_pixels[i]), db = cv::norm(b[i] - truth_pixels[i]);
    if (!(da <= options.corner_max_shift_px && db <= options.corner_max_shift_px)) {
      ++report->corners_dropped;
      continue;
    }
    const double dab = cv::norm(a[i] - b[i]);
    sum_ab += dab * dab;
    sum_a += da * da;
    sum_b += db * db;
    report->corner_max_px = std::max(report->corner_max_px, dab);
    ++report->corners;
  }
  if (report->corners == 0) return;
  report->corner_rms_px = std::sqrt(sum_ab / report->corners);
  report->omni3d_corner_rms_px = std::sqrt(sum_a / report->corners);
  report->povray_corner_rms_px = std::sqrt(sum_b / report->corners);
}

}  // namespace

std::string AgreementOptions::invalid_reason() const {
  if (samples_per_axis < 1 || samples_per_axis > 9) return "samples_per_axis must be in 1..9";
  if (threads < 0) return "threads must be >= 0";
  if (corner_half_window < 2) return "corner_half_window must be >= 2";
  if (!(corner_max_shift_px > 0)) return "corner_max_shift_px must be > 0";
  return pov_export.invalid_reason();
}

std::string AgreementReport::brief() const {
  std::ostringstream out;
  out << sensor << " " << width << "x" << height << " at " << samples_per_axis << "x"
      << samples_per_axis << " spp: PSNR " << psnr_db << " dB in the disc (" << disc_pixels
      << " px, rms " << rms_difference << ", max " << max_abs_difference << "); corners "
      << corner_rms_px << " px rms, " << corner_max_px << " px max over " << corners << " (dropped "
      << corners_dropped << "); vs truth: omni3d " << omni3d_corner_rms_px << " px, POV-Ray "
      << povray_corner_rms_px << " px rms; omni3d " << omni3d_seconds << " s, POV-Ray "
      << povray_seconds << " s (parse " << povray_parse_seconds << ", trace "
      << povray_trace_seconds << ")";
  return out.str();
}

nlohmann::json AgreementReport::to_json(bool with_times) const {
  nlohmann::json out = {{"width", width},
                        {"height", height},
                        {"samples_per_axis", samples_per_axis},
                        {"disc_pixels", disc_pixels},
                        {"psnr_db", psnr_db},
                        {"rms_difference", rms_difference},
                        {"max_abs_difference", max_abs_difference},
                        {"corners", corners},
                        {"corners_dropped", corners_dropped},
                        {"corner_rms_px", corner_rms_px},
                        {"corner_max_px", corner_max_px},
                        {"omni3d_corner_rms_px", omni3d_corner_rms_px},
                        {"povray_corner_rms_px", povray_corner_rms_px}};
  if (with_times) {
    out["omni3d_seconds"] = omni3d_seconds;
    out["povray_seconds"] = povray_seconds;
    out["povray_parse_seconds"] = povray_parse_seconds;
    out["povray_trace_seconds"] = povray_trace_seconds;
  }
  return out;
}

std::uintmax_t agreement_disk_bytes(const Scene& scene,
                                    const std::vector<const DesignSensor*>& sensors,
                                    const TrajectoryFrame& frame, const AgreementOptions& options) {
  const PovExporter exporter(scene, options.pov_export);
  std::uintmax_t bytes = exporter.texture_bytes();
  const auto n = static_cast<std::uintmax_t>(options.samples_per_axis);
  for (const DesignSensor* sensor : sensors) {
    const auto pixels = static_cast<std::uintmax_t>(sensor->spec.camera.width) *
                        static_cast<std::uintmax_t>(sensor->spec.camera.height);
    bytes += exporter.sensor_scene(*sensor, frame.world_from_rig, "").size() +
             pixels * (16 * n * n + 3 * 4);
  }
  return bytes;
}

AgreementReport compare_renderers(const Scene& scene, const SensorDesign& design,
                                  const DesignSensor& sensor, const TrajectoryFrame& frame,
                                  const std::filesystem::path& work_dir,
                                  const AgreementOptions& options) {
  if (std::string reason = options.invalid_reason(); !reason.empty()) {
    throw std::invalid_argument("AgreementOptions: " + reason);
  }
  AgreementReport report;
  report.sensor = sensor.name;
  report.width = sensor.spec.camera.width;
  report.height = sensor.spec.camera.height;
  report.samples_per_axis = options.samples_per_axis;

  // POV-Ray: export, render n times larger, box-filter.
  const PovExporter exporter(scene, options.pov_export);
  exporter.write_textures(work_dir);
  const std::string pov_name = "compare_" + sensor.name + ".pov";
  write_file_atomic(work_dir / pov_name,
                    exporter.sensor_scene(sensor, frame.world_from_rig, "renderer comparison"));
  PovrayOptions povray = options.povray;
  povray.samples_per_axis = options.samples_per_axis;
  povray.native_antialiasing = false;
  const PovrayResult pov =
      render_with_povray(work_dir / pov_name, report.width, report.height, povray);
  report.povray_seconds = pov.seconds;
  report.povray_parse_seconds = pov.parse_seconds;
  report.povray_trace_seconds = pov.trace_seconds;

  // Ours.
  RenderOptions render_options;
  render_options.samples_per_axis = options.samples_per_axis;
  // Like for like: POV-Ray renders n x n times the resolution without its own anti-aliasing,
  // box-filtered, i.e. a regular n x n grid per pixel (options.sampling is kGrid by default).
  render_options.sampling = options.sampling;
  render_options.threads = options.threads;
  render_options.exposure = options.pov_export.exposure;
  render_options.progress = false;
  Stopwatch watch;
  const Renderer renderer(scene);
  const Rigid3d world_from_sensor = frame.world_from_rig * sensor.rig_from_sensor;
  const RenderedImage ours = renderer.render(sensor.spec, world_from_sensor, render_options);
  report.omni3d_seconds = watch.lap();

  const cv::Mat a = clamped(ours.radiance), b = clamped(pov.radiance);
  compare_pixels(a, b, ours.mask, &report);
  const FrameTruth truth = frame_truth(renderer, scene, design, frame, 0);
  for (const SensorFrameTruth& sensor_truth : truth.sensors) {
    if (sensor_truth.sensor == sensor.name) compare_corners(a, b, sensor_truth, options, &report);
  }
  if (options.write_images) {
    write_image(work_dir / ("omni3d_" + sensor.name + ".exr"), a, ImageBits::kFloat);
    write_image(work_dir / ("povray_" + sensor.name + ".exr"), b, ImageBits::kFloat);
    cv::Mat difference = a - b;
    write_image(work_dir / ("difference_" + sensor.name + ".exr"), difference, ImageBits::kFloat);
  }
  return report;
}

}  // namespace omni3d::sim
