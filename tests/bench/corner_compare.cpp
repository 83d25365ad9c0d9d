// Corner refinements compared on the real sets (tests/data/realdata): for every view both our
// detector and findChessboardCornersSB found, several refinements of our grid, calibrated through
// our solver on the same views. A measuring tool (no truth), for issue 12's last figure.
//
//   build/tests/bench/corner_compare [--set MiniOmni] [--threads 2] [--crops DIR]
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "omni3d/board/board_detect.h"
#include "omni3d/board/board_pose.h"
#include "omni3d/board/corner_refine.h"
#include "omni3d/calib/calibration.h"
#include "omni3d/calib/view_checks.h"
#include "omni3d/image/mirror_circle.h"
#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"
#include "omni3d/pipelines/detect_images.h"
#include "real_sets.h"

namespace omni3d {
namespace {

namespace fs = std::filesystem;
using Corners = std::vector<Eigen::Vector2d>;

struct Image {
  std::string name;
  cv::Mat gray;  // float
  cv::Mat gray8;
  std::optional<Corners> subpix, sb, ours;
  std::optional<MirrorCircle> circle;
  UnifiedCamera<double> camera;
};

using Refinement =
    std::function<void(const Image&, const BoardSpec&, const Corners& subpix, Corners* out)>;

// The calibration of a set of corners: rms and per-corner residual norms.
struct Fit {
  double rms = -1;
  std::vector<Corners> residuals;  // per view, per corner (pixel)
  std::vector<double> view_rms;
};

Fit calibrate_views(const std::vector<std::string>& names, const std::vector<Corners>& corners,
                    const BoardSpec& board, const Eigen::Vector2d& pp) {
  Fit fit;
  std::vector<CalibrationView> views;
  for (size_t i = 0; i < names.size(); ++i) views.push_back({names[i], corners[i]});
  CalibrationOptions options;
  options.init.principal_point = pp;
  options.compute_covariance = false;
  try {
    const CalibrationReport report = calibrate(views, board, options);
    fit.rms = report.rms_px;
    const std::vector<Eigen::Vector3d> points = board.points();
    for (const ViewResult& v : report.views) {
      const size_t i = std::find(names.begin(), names.end(), v.name) - names.begin();
      Corners r;
      for (size_t k = 0; k < points.size(); ++k) {
        Eigen::Vector2d px = Eigen::Vector2d::Zero();
        report.camera.project(v.sensor_from_board * points[k], &px);
        r.push_back(corners[i][k] - px);
      }
      fit.residuals.push_back(r);
      fit.view_rms.push_back(v.rms_px);
    }
  } catch (const EstimationError& e) {
    std::printf("  calibration failed: %s\n", e.what());
  }
  return fit;
}

// A saddle point fit: a quadratic fitted (Gaussian weights) to the blurred image around the
// estimate; its stationary point; repeated.
bool saddle_fit(const cv::Mat& blurred, int half, Eigen::Vector2d* corner) {
  Eigen::Vector2d c = *corner;
  const Eigen::Vector2d start = c;
  const double sigma2 = 0.5 * half * half;
  for (int it = 0; it < 10; ++it) {
    Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
    for (int dy = -half; dy <= half; ++dy) {
      for (int dx = -half; dx <= half; ++dx) {
        const double x = c.x() + dx, y = c.y() + dy;
        const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
        if (x0 < 0 || y0 < 0 || x0 + 1 >= blurred.cols || y0 + 1 >= blurred.rows) return false;
        const double fx = x - x0, fy = y - y0;
        const float* r0 = blurred.ptr<float>(y0);
        const float* r1 = blurred.ptr<float>(y0 + 1);
        const double v = (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x0 + 1]) +
                         fy * ((1 - fx) * r1[x0] + fx * r1[x0 + 1]);
        const double w = std::exp(-0.5 * (dx * dx + dy * dy) / sigma2);
        Eigen::Matrix<double, 6, 1> m;
        m << dx * dx, dx * dy, dy * dy, dx, dy, 1;
        a += w * m * m.transpose();
        b += w * m * v;
      }
    }
    const Eigen::Matrix<double, 6, 1> p = a.ldlt().solve(b);
    Eigen::Matrix2d h;
    h << 2 * p(0), p(1), p(1), 2 * p(2);
    if (!(h.determinant() < 0)) return false;  // not a saddle
    const Eigen::Vector2d step = -h.inverse() * Eigen::Vector2d(p(3), p(4));
    if (!(step.norm() < half)) return false;
    c += step;
    if ((c - start).norm() > 0.5 * half + 1) return false;
    if (step.norm() < 1e-4) break;
  }
  *corner = c;
  return true;
}

// A grid turned by 180 degrees (cols + rows even) into the order of `reference`.
void in_order_of(const Corners& reference, Corners* grid) {
  double direct = 0, turned = 0;
  for (size_t k = 0; k < grid->size(); ++k) {
    direct += ((*grid)[k] - reference[k]).norm();
    turned += ((*grid)[grid->size() - 1 - k] - reference[k]).norm();
  }
  if (turned < direct) std::reverse(grid->begin(), grid->end());
}

// Every corner's distance between ours (the detector's), SB's and cornerSubPix's, and its
// distance to the mirror circle's centre; crops (x12) in `dir` around the corners where ours and
// SB's differ by more than 0.7 px: ours red, SB's green, cornerSubPix's blue.
void write_crops(const Image& im, const BoardSpec& board, const std::string& dir) {
  const double cx = im.circle ? im.circle->centre.x() : im.gray.cols / 2.0;
  const double cy = im.circle ? im.circle->centre.y() : im.gray.rows / 2.0;
  for (size_t k = 0; k < im.ours->size(); ++k) {
    const Eigen::Vector2d o = (*im.ours)[k], b = (*im.sb)[k], s = (*im.subpix)[k];
    const double d = (o - b).norm();
    std::printf("    corner %s (%zu,%zu) ours-SB %.2f  ours-subpix %.2f  radius %.1f\n",
                im.name.c_str(), k / board.cols, k % board.cols, d, (o - s).norm(),
                std::hypot(o.x() - cx, o.y() - cy));
    if (d < 0.7) continue;
    constexpr int kHalf = 12, kScale = 12;
    const int x0 = static_cast<int>(o.x()) - kHalf, y0 = static_cast<int>(o.y()) - kHalf;
    if (x0 < 0 || y0 < 0 || x0 + 2 * kHalf >= im.gray.cols || y0 + 2 * kHalf >= im.gray.rows) {
      continue;
    }
    cv::Mat crop;
    cv::resize(im.gray8(cv::Rect(x0, y0, 2 * kHalf, 2 * kHalf)), crop, cv::Size(), kScale, kScale,
               cv::INTER_NEAREST);
    cv::cvtColor(crop, crop, cv::COLOR_GRAY2BGR);
    const auto mark = [&](const Eigen::Vector2d& p, cv::Scalar colour) {
      cv::circle(crop, cv::Point((p.x() - x0 + 0.5) * kScale, (p.y() - y0 + 0.5) * kScale), 4,
                 colour, -1);
    };
    mark(s, {255, 0, 0});
    mark(b, {0, 255, 0});
    mark(o, {0, 0, 255});
    write_image(dir + "/" + im.name + "_" + std::to_string(k / board.cols) + "_" +
                    std::to_string(k % board.cols) + ".png",
                crop, ImageBits::k8);
  }
}

int nearest_window(const BoardSpec& board, const Corners& corners, int r, int c, double factor,
                   int max_window) {
  double nearest = 1e30;
  for (const auto& [dr, dc] : {std::pair{0, 1}, {0, -1}, {1, 0}, {-1, 0}}) {
    if (r + dr < 0 || r + dr >= board.rows || c + dc < 0 || c + dc >= board.cols) continue;
    nearest = std::min(nearest,
                       (corners[board.index(r + dr, c + dc)] - corners[board.index(r, c)]).norm());
  }
  return std::clamp(static_cast<int>(factor * nearest), 2, max_window);
}

// Where ours lose to SB's: each calibration's residuals (each through its own fit) per corner,
// binned by the corner's window (half the distance to its nearest neighbour, as the gnomonic
// refinement's) and by its distance to the mirror circle's centre over the circle's radius (in
// tenths).
void print_residuals_by_corner(const std::vector<const Image*>& common, const BoardSpec& board,
                               const Fit& ours, const Fit& sb) {
  if (ours.residuals.size() != common.size() || sb.residuals.size() != common.size()) return;
  std::map<int, std::array<double, 3>> by_window, by_radius;  // n, sum ours^2, sum SB^2
  for (size_t v = 0; v < common.size(); ++v) {
    const Image& im = *common[v];
    // The image's circle (image_circle), else its inscribed circle.
    const Eigen::Vector2d centre =
        im.circle ? im.circle->centre
                  : Eigen::Vector2d((im.gray.cols - 1) / 2.0, (im.gray.rows - 1) / 2.0);
    const double radius =
        im.circle ? im.circle->radius_px : 0.5 * std::min(im.gray.cols, im.gray.rows);
    for (int r = 0; r < board.rows; ++r) {
      for (int c = 0; c < board.cols; ++c) {
        const int k = board.index(r, c);
        const double o = ours.residuals[v][k].squaredNorm(), b = sb.residuals[v][k].squaredNorm();
        const int w = nearest_window(board, *im.ours, r, c, 0.5, 7);
        const double rho = ((*im.ours)[k] - centre).norm() / radius;
        for (auto* bins : {&by_window, &by_radius}) {
          const int key = bins == &by_window ? w : static_cast<int>(10 * rho);
          auto& bin = (*bins)[key];
          bin[0] += 1;
          bin[1] += o;
          bin[2] += b;
        }
      }
    }
  }
  for (const auto* bins : {&by_window, &by_radius}) {
    std::printf("  residual rms, ours / SB's, by %s:", bins == &by_window ? "window px" : "radius");
    for (const auto& [key, bin] : *bins) {
      std::printf(" %s%d: %.3f / %.3f (%d)", bins == &by_window ? "w" : "r", key,
                  std::sqrt(bin[1] / bin[0]), std::sqrt(bin[2] / bin[0]), static_cast<int>(bin[0]));
    }
    std::printf("\n");
  }
}

}  // namespace
}  // namespace omni3d

int main(int argc, char** argv) {
  using namespace omni3d;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  fs::path dir = fs::path(OMNI3D_SOURCE_DIR) / "tests/data/realdata/ocamcalib";
  int threads = 2;
  std::string only, crops;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--set")) only = argv[i + 1];
    if (!std::strcmp(argv[i], "--crops")) crops = argv[i + 1];
  }
  for (const RealSet& set : kRealSets) {
    if (!only.empty() && only != set.prefix) continue;
    const BoardSpec& board = set.board;
    const std::vector<fs::path> files = real_set_images(dir, set.prefix);
    std::vector<Image> images(files.size());
    BoardDetectionOptions plain;
    plain.gnomonic_refinement = false;  // corners_px: cornerSubPix's
    plain.repair_outliers = false;
    for_each_image_in_parallel(files.size(), threads, [&](size_t i) {
      Image& im = images[i];
      im.name = files[i].filename().string();
      const cv::Mat image = read_image(files[i]);
      im.gray = to_gray_float(image);
      im.gray.convertTo(im.gray8, CV_8U, 255.0);
      const BoardDetection d = BoardDetector(board, plain).detect(image);
      // The set's circles as the calibration pipeline's (pipelines::image_circle); the detector's
      // model from its own circle (none where the classic detector found the board).
      im.circle = pipelines::image_circle(d.circle, image, i, plain);
      const MirrorCircle used =
          d.circle
              ? *d.circle
              : MirrorCircle{Eigen::Vector2d((im.gray.cols - 1) / 2.0, (im.gray.rows - 1) / 2.0),
                             0.5 * std::min(im.gray.cols, im.gray.rows), 0.0};
      im.camera = approximate_camera(used, plain.rim_zs, true);
      if (d.found) im.subpix = d.corners_px;
      const BoardDetection full = BoardDetector(board, BoardDetectionOptions{}).detect(image);
      if (full.found) im.ours = full.corners_px;
      std::vector<cv::Point2f> found;
      if (cv::findChessboardCornersSB(
              im.gray8, cv::Size(board.cols, board.rows), found,
              cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_EXHAUSTIVE | cv::CALIB_CB_ACCURACY)) {
        im.sb = in_board_order(im.gray, board, found);
      }
    });
    std::vector<std::optional<MirrorCircle>> circles;
    for (const Image& im : images) circles.push_back(im.circle);
    const std::optional<MirrorCircle> circle = pipelines::set_mirror_circle(circles);
    const Eigen::Vector2d pp =
        circle ? circle->centre
               : Eigen::Vector2d((images[0].gray.cols - 1) / 2.0, (images[0].gray.rows - 1) / 2.0);
    std::vector<const Image*> common;
    for (const Image& im : images) {
      if (im.subpix && im.sb && im.ours) common.push_back(&im);
    }
    std::printf("%s: %zu views with ours and SB\n", set.prefix.c_str(), common.size());

    // Window-size histogram of our grids (min_window of the gnomonic refinement: 4).
    std::map<int, int> windows;
    for (const Image* im : common) {
      for (int r = 0; r < board.rows; ++r)
        for (int c = 0; c < board.cols; ++c)
          ++windows[nearest_window(board, *im->subpix, r, c, 0.35, 7)];
    }
    std::printf("  gnomonic windows:");
    for (const auto& [w, n] : windows) std::printf(" %d:%d", w, n);
    std::printf("\n");

    CornerRefineOptions base;
    base.max_window = 7;
    std::vector<std::pair<std::string, Refinement>> refinements;
    // Without the repair of outlying corners (repair_grid_outliers) and with it; gnomonic on
    // windows >= min_window (4 before issue 12's last figure, 2 now).
    for (const bool repair : {false, true}) {
      for (const int mw : {4, 2}) {
        CornerRefineOptions o = base;
        o.min_window = mw;
        const std::string tag =
            std::string(repair ? "repaired" : "unrepaired") + ", min_window " + std::to_string(mw);
        refinements.push_back({"subpix " + tag, [=](const Image& im, const BoardSpec& b,
                                                    const Corners& s, Corners* out) {
                                 *out = s;
                                 if (repair) repair_grid_outliers(im.gray, b, im.camera, 7, out);
                               }});
        refinements.push_back({"chosen " + tag, [=](const Image& im, const BoardSpec& b,
                                                    const Corners& s, Corners* out) {
                                 Corners fixed = s;
                                 if (repair) repair_grid_outliers(im.gray, b, im.camera, 7, &fixed);
                                 *out = fixed;
                                 refine_corners_gnomonic(im.gray, b, im.camera, o, out);
                                 choose_smoother_grid(b, fixed, out);
                               }});
      }
    }
    refinements.push_back(
        {"ours (the detector)",
         [](const Image& im, const BoardSpec&, const Corners&, Corners* out) { *out = *im.ours; }});
    refinements.push_back({"SB", [](const Image& im, const BoardSpec&, const Corners&,
                                    Corners* out) { *out = *im.sb; }});
    refinements.push_back({"saddle fit (quadratic, blur 1.5)",
                           [](const Image& im, const BoardSpec& b, const Corners& s, Corners* out) {
                             cv::Mat blurred;
                             cv::GaussianBlur(im.gray, blurred, cv::Size(0, 0), 1.5);
                             *out = s;
                             for (int r = 0; r < b.rows; ++r) {
                               for (int c = 0; c < b.cols; ++c) {
                                 const int w = nearest_window(b, s, r, c, 0.35, 7);
                                 saddle_fit(blurred, std::max(w, 3), &(*out)[b.index(r, c)]);
                               }
                             }
                           }});
    refinements.push_back({"find4QuadCornerSubpix 5",
                           [](const Image& im, const BoardSpec&, const Corners& s, Corners* out) {
                             std::vector<cv::Point2f> p;
                             for (const auto& q : s) p.emplace_back(q.x(), q.y());
                             cv::find4QuadCornerSubpix(im.gray8, p, cv::Size(5, 5));
                             out->clear();
                             for (const auto& q : p) out->emplace_back(q.x, q.y);
                           }});
    refinements.push_back({"gnomonic from SB start", [base](const Image& im, const BoardSpec& b,
                                                            const Corners&, Corners* out) {
                             *out = *im.sb;
                             refine_corners_gnomonic(im.gray, b, im.camera, base, out);
                           }});

    // Our grid in SB's order when it is SB's turned by 180 degrees (cols + rows even).
    for (const Image* im : common) {
      Corners& s = const_cast<Corners&>(*im->subpix);
      in_order_of(*im->sb, &s);
      in_order_of(*im->sb, &const_cast<Corners&>(*im->ours));
      if (!crops.empty()) write_crops(*im, board, crops);
      std::printf("  %s: subpix - SB per corner, largest:", im->name.c_str());
      std::vector<std::pair<double, int>> d;
      for (size_t k = 0; k < s.size(); ++k) d.push_back({(s[k] - (*im->sb)[k]).norm(), (int)k});
      std::sort(d.rbegin(), d.rend());
      for (int j = 0; j < 6; ++j) {
        const int k = d[j].second;
        std::printf(" (%d,%d) %.2f w%d", k / board.cols, k % board.cols, d[j].first,
                    nearest_window(board, s, k / board.cols, k % board.cols, 0.35, 7));
      }
      std::printf("\n");
    }
    std::vector<std::string> names;
    for (const Image* im : common) names.push_back(im->name);
    std::vector<Corners> sb_corners;
    for (const Image* im : common) sb_corners.push_back(*im->sb);
    std::map<std::string, Fit> fits;
    for (const auto& [label, refine] : refinements) {
      std::vector<Corners> corners;
      double roughness = 0, diff_sb = 0;
      int n = 0;
      for (const Image* im : common) {
        Corners out;
        refine(*im, board, *im->subpix, &out);
        roughness += grid_roughness(board, out);
        for (size_t k = 0; k < out.size(); ++k) diff_sb += (out[k] - (*im->sb)[k]).norm();
        n += static_cast<int>(out.size());
        corners.push_back(out);
      }
      const Fit fit = calibrate_views(names, corners, board, pp);
      std::printf("  %-36s rms %.4f  roughness %.4f  |x - SB| %.4f  views:", label.c_str(), fit.rms,
                  roughness / common.size(), diff_sb / n);
      for (double v : fit.view_rms) std::printf(" %.2f", v);
      std::printf("\n");
      fits[label] = fit;
    }
    print_residuals_by_corner(common, board, fits["ours (the detector)"], fits["SB"]);
  }
  return 0;
}
