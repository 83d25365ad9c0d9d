#include "omni3d/pipelines/calibration_reports.h"

#include <algorithm>
#include <optional>
#include <utility>

#include <nlohmann/json.hpp>

#include "omni3d/calib_report/calib_report.h"
#include "omni3d/io/image_io.h"

namespace omni3d::pipelines {
namespace {

// The report's part of one sensor of a rig: its residuals under the rig; its parameters' std devs
// and correlations from its own calibration when it was calibrated here and not refined jointly.
calib_report::SensorData rig_report_sensor(const calib_report::RigData& rig, bool high,
                                           const cv::Mat& first_image,
                                           const std::optional<CalibrationReport>& own,
                                           const std::string& calib_file) {
  const UnifiedCamera<double>& camera = high ? rig.report.rig.high : rig.report.rig.low;
  const std::string first = high ? rig.high_images.front() : rig.low_images.front();
  calib_report::SensorData data = calib_report::rig_sensor_data(
      rig, high, calib_report::image_disc(first_image, first, camera, rig.width, rig.height));
  const bool refined = !std::all_of(data.held.begin(), data.held.end(), [](bool h) { return h; });
  if (own && !refined) {
    data.held = own->fixed;
    data.std_dev = own->std_dev;
    data.correlation = own->correlation;
    data.notes = own->correlation_warnings;
    data.notes.push_back("intrinsics from this sensor's own calibration: " + own->brief());
  } else if (!refined) {
    data.notes.push_back("intrinsics from " + calib_file + ", held");
  } else {
    data.notes.push_back("intrinsics refined jointly with the relative pose");
  }
  return data;
}

}  // namespace

void write_calibrate_report(const std::filesystem::path& dir, const CalibrationReport& report,
                            const CornersFile& corners, const BoardSpec& board,
                            const CalibrateReportParams& params) {
  const std::string first = report.views.front().name;
  const cv::Mat image = std::filesystem::is_regular_file(first) ? read_image(first) : cv::Mat();
  const calib_report::Disc disc = calib_report::image_disc(
      image, first, report.camera, corners.image_width, corners.image_height);
  calib_report::write_calibration_report(dir, [&](const std::filesystem::path& staging) {
    const calib_report::SensorData data =
        calib_report::sensor_data("calibration", report, corners.views, board, corners.image_width,
                                  corners.image_height, disc);
    nlohmann::json stage = calib_report::sensor_stage(data, staging / "calibration");
    stage["params"] = {
        {"board", params.board},
        {"square_m", params.square_m},
        {"images", static_cast<int>(corners.views.size() + corners.rejected.size())}};
    return calib_report::report_metrics("Calibration report",
                                        "omni3d calibrate: " + report.brief() + ".", params.out,
                                        {{"calibration", stage}});
  });
}

void write_stereo_calibrate_report(const std::filesystem::path& dir, const BoardPairs& pairs,
                                   const StereoCalibrationRun& run,
                                   const StereoCalibrateReportParams& params) {
  const StereoCalibrationReport& report = run.report;
  calib_report::RigData rig{
      report, pairs.views, {}, {}, pairs.skipped, pairs.first_low.cols, pairs.first_low.rows};
  for (size_t i = 0; i < pairs.low.size() && i < params.low.size(); ++i) {
    if (!pairs.low[i] || !pairs.high[i]) continue;
    rig.low_images.push_back(params.low[i]);
    rig.high_images.push_back(params.high[i]);
  }
  calib_report::write_calibration_report(dir, [&](const std::filesystem::path& staging) {
    std::vector<std::pair<std::string, nlohmann::json>> stages;
    stages.emplace_back("rig", calib_report::rig_stage(rig, staging / "rig"));
    for (const bool high : {false, true}) {
      const calib_report::SensorData data = rig_report_sensor(
          rig, high, high ? pairs.first_high : pairs.first_low, high ? run.high_own : run.low_own,
          high ? params.calib_high : params.calib_low);
      stages.emplace_back(data.name, calib_report::sensor_stage(data, staging / data.name));
    }
    return calib_report::report_metrics("Stereo calibration report",
                                        "omni3d stereo-calibrate: " + report.brief() + ".",
                                        params.out, stages);
  });
}

}  // namespace omni3d::pipelines
