#pragma once
// The calibration report (`omni3d calibrate ... --report DIR`, `omni3d stereo-calibrate ...
// --report DIR`): what a user reads to decide whether to recalibrate, written from the
// calibration's outputs alone, as a scenario report is written from metrics.json.
//
//   write_calibration_report("DIR", [&](const std::filesystem::path& staging) {
//     const SensorData s = sensor_data("calibration", report, corners.views, board, w, h, disc);
//     return report_metrics("Calibration", "...", "CALIB.yaml",
//                           {{"calibration", sensor_stage(s, staging / "calibration")}});
//   });
//
// DIR (an output folder: StagingDir, replaced only when it is omni3d's) holds metrics.json (the
// data: reports/report.h's format, one "stage" per sensor and one for the rig), the figures'
// data and PNGs in DIR/<stage>/ (matplotlib, reports/plots/figures.py) and report.html /
// report.md written from metrics.json alone (every text escaped). Per sensor: the residual of
// every corner of every view (arrows on the image and a scatter, per view), their histogram, the
// rms per view (the views left out too, with the reason, and views far above the median flagged),
// the board's coverage of the mirror disc and the cells where no board was seen, every parameter
// with its standard deviation, the strongest correlations and the correlation matrix. For a rig:
// the same per pair and sensor, the relative pose and baseline with their standard deviations and
// the epipolar curves of corners of a pair.
#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "omni3d/calib/calibration.h"
#include "omni3d/stereo/stereo_calibration.h"

namespace omni3d::calib_report {

// The mirror's border circle in pixels (the image disc the board should cover), and where it
// came from ("mirror border circle of IMAGE", "...").
struct Disc {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius_px = 0.0;
  std::string source;
};

// The mirror's border circle found in `image` (image/mirror_circle.h; `name` says which), else
// the circle about the camera's principal point that reaches the nearest image border.
Disc image_disc(const cv::Mat& image, const std::string& name, const UnifiedCamera<double>& camera,
                int width, int height);

// The residuals of one view: reprojected minus detected corner, in board order.
struct ViewResiduals {
  std::string name;
  std::vector<Eigen::Vector2d> detected_px;
  std::vector<Eigen::Vector2d> residual_px;  // NaN where the point does not project
  double rms_px = 0.0;  // sqrt of the mean squared length of the residuals (+inf: one is NaN)
  bool used = true;     // false: left out of the calibration (its residuals are under a pose
                        // estimated afterwards from its own corners, when one could be)
  std::string reason;   // why it was left out
  bool high = false;    // used, but its rms is above kHighViewRmsFactor x the median of the used
};

inline constexpr double kHighViewRmsFactor = 3.0;
// At most this many views get a figure of their own (a matplotlib figure costs about a CPU
// second): with more, the views with the largest rms, the others in the table only.
inline constexpr size_t kMaxViewFigures = 40;
// The views that get a figure: every one, or the kMaxViewFigures with the largest rms, in order.
std::vector<size_t> views_with_figures(const std::vector<ViewResiduals>& views);

// The residuals of the corners of one board in one image under a camera and pose.
ViewResiduals view_residuals(const std::string& name, const UnifiedCamera<double>& camera,
                             const Rigid3d& sensor_from_board,
                             const std::vector<Eigen::Vector2d>& corners_px,
                             const std::vector<Eigen::Vector3d>& board_points);

// Sets `high` on the used views whose rms exceeds kHighViewRmsFactor x the median of the used
// views' rms.
void flag_high_views(std::vector<ViewResiduals>* views);

// Counts of values in `bins` equal bins over [0, largest value] (every value counted once).
struct Histogram {
  std::vector<double> edges;  // bins + 1
  std::vector<int> counts;
};
Histogram histogram(const std::vector<double>& values, int bins);

// Pairs of estimated parameters by decreasing |correlation| (NaN pairs, held ones, left out).
struct Correlation {
  std::string a, b;
  double value = 0.0;
};
std::vector<Correlation> strongest_correlations(const Eigen::Matrix<double, 11, 11>& correlation,
                                                size_t count);

// The board's coverage of the disc (calib/view_coverage.h's cells): percent of the disc's cells
// that some used view's corners fall in, and the cells none does, as boxes and in words.
struct Coverage {
  int cells = 8;
  int cells_to_cover = 0;
  double percent = 0.0;
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> uncovered;  // cell boxes, pixels
  std::string where;  // "near the rim at the top (3 cells), ..." or "" when all are covered
};
Coverage board_coverage(const std::vector<ViewResiduals>& views, int width, int height,
                        const Disc& disc, int cells = 8);

// One sensor's calibration as the report reads it.
struct SensorData {
  std::string name;  // the stage's name: "calibration", "low", "high"
  UnifiedCamera<double> camera;
  std::array<bool, 11> held{};
  std::array<double, 11> std_dev{};
  Eigen::Matrix<double, 11, 11> correlation = Eigen::Matrix<double, 11, 11>::Constant(NAN);
  std::vector<ViewResiduals> views;                      // used then left out
  std::vector<RejectedView> rejected_without_residuals;  // e.g. no board found in the image
  int width = 0, height = 0;
  Disc disc;
  std::vector<std::string> notes;  // e.g. the correlation warnings, Ceres' termination
};

// A mono calibration: the used views' residuals under their refined poses; each rejected view
// with the board's corner count gets a pose from its own corners under the calibrated camera
// (its residuals shown, marked left out), the others are listed with their reason.
SensorData sensor_data(const std::string& name, const CalibrationReport& report,
                       const std::vector<CalibrationView>& views, const BoardSpec& board, int width,
                       int height, const Disc& disc);

// The stage result of one sensor (metrics, tables, figures in `stage_dir`).
nlohmann::json sensor_stage(const SensorData& sensor, const std::filesystem::path& stage_dir);

// The rig: per pair and sensor the residuals (as above), the relative pose and baseline with
// their standard deviations, the epipolar curves of five corners of the first pair.
struct RigData {
  StereoCalibrationReport report;
  std::vector<StereoView> views;                     // as given to calibrate_stereo
  std::vector<std::string> low_images, high_images;  // per view: the image files (may be "")
  std::vector<std::string> skipped;                  // pairs left out, "file: reason"
  int width = 0, height = 0;                         // of the low images (both the same)
};
nlohmann::json rig_stage(const RigData& rig, const std::filesystem::path& stage_dir);
// The two sensors' data under the rig's refined cameras and poses.
SensorData rig_sensor_data(const RigData& rig, bool high, const Disc& disc);

// The report's data: {"title", "description", "file", "stage_order", "stages"} with the given
// stages (reports/report.h).
nlohmann::json report_metrics(const std::string& title, const std::string& description,
                              const std::string& output_file,
                              const std::vector<std::pair<std::string, nlohmann::json>>& stages);

// Builds DIR: `fill(staging folder)` writes each stage's data into <staging>/<stage> and returns
// the report's data (report_metrics); then metrics.json, the figures, report.html and report.md,
// and the folder is swapped in (nothing half-written on failure).
void write_calibration_report(
    const std::filesystem::path& dir,
    const std::function<nlohmann::json(const std::filesystem::path&)>& fill);

}  // namespace omni3d::calib_report
