// Issue 26 part 3: stereo calibration without calibration files, omni3d's default path beside
// cv::omnidir::stereoCalibrate on the same pairs, scored against the render's truth. Run by
// tests/stereo/stereo_unseen.sh (which renders the pairs and runs `omni3d stereo-calibrate`).
//
//   build/tests/stereo/stereo_unseen RENDER_DIR stereo_calib.yaml [--board 8x6] [--square 0.04]
//                                   [--max-pct X] [--omnidir 0]
// RENDER_DIR: an `omni3d render` stereo sequence (truth.json: its true high_from_low, read for the
// scores only). stereo_calib.yaml: `omni3d stereo-calibrate`'s output on its pairs without
// --calib-* (the default path). The tool detects the board in the same pairs (omni3d_board, no
// calibration), orders the corners of each pair by the default rig's cameras (board_order.h:
// estimated, not true), and gives them to cv::omnidir::stereoCalibrate (the board mirrored,
// y -> -y, for its gamma_v > 0: the baseline's length is the same). Prints the baseline error of
// each; exit 4 when the default's exceeds --max-pct (the check), 2 for unreadable inputs. A
// failure of cv::omnidir is printed, not an exit.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/ccalib/omnidir.hpp>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/sequence.h"
#include "omni3d/pipelines/stereo_calib_file.h"
#include "omni3d/pipelines/stereo_calibrate.h"
#include "omni3d/stereo/board_order.h"
#include "omni3d/stereo/board_pairs.h"

namespace omni3d {
namespace {

namespace fs = std::filesystem;

struct Args {
  fs::path render, rig;
  BoardSpec board{8, 6, 0.04};
  double max_pct = -1;  // < 0: no check
  bool omnidir = true;  // --omnidir 0: the default's check alone (ctest)
};

Args parse(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: stereo_unseen RENDER_DIR stereo_calib.yaml [--board 8x6] [--square 0.04] "
                 "[--max-pct X]\n";
    std::exit(2);
  }
  Args a;
  a.render = argv[1];
  a.rig = argv[2];
  for (int i = 3; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--board")) {
      std::sscanf(argv[i + 1], "%dx%d", &a.board.cols, &a.board.rows);
    } else if (!std::strcmp(argv[i], "--square")) {
      a.board.square_m = std::atof(argv[i + 1]);
    } else if (!std::strcmp(argv[i], "--max-pct")) {
      a.max_pct = std::atof(argv[i + 1]);
    } else if (!std::strcmp(argv[i], "--omnidir")) {
      a.omnidir = std::strcmp(argv[i + 1], "0") != 0;
    }
  }
  return a;
}

// Scoring only: the true baseline of the render.
double true_baseline_m(const fs::path& render) {
  const nlohmann::json truth = nlohmann::json::parse(read_text_file(render / "truth.json"));
  const nlohmann::json& t = truth.at("high_from_low").at("translation");
  return std::hypot(t[0].get<double>(), t[1].get<double>(), t[2].get<double>());
}

// cv::omnidir::stereoCalibrate on the views (corners in board order in both images): its
// baseline, metres (NaN when it fails, with the reason printed).
double omnidir_baseline_m(const std::vector<StereoView>& views, const cv::Size& size, int flags) {
  std::vector<cv::Mat> object, low, high;
  for (const StereoView& v : views) {
    const int n = static_cast<int>(v.board_points.size());
    cv::Mat o(1, n, CV_64FC3), l(1, n, CV_64FC2), h(1, n, CV_64FC2);
    for (int k = 0; k < n; ++k) {
      o.at<cv::Vec3d>(0, k) = cv::Vec3d(v.board_points[k].x(), -v.board_points[k].y(), 0);
      l.at<cv::Vec2d>(0, k) = cv::Vec2d(v.corners_low[k].x(), v.corners_low[k].y());
      h.at<cv::Vec2d>(0, k) = cv::Vec2d(v.corners_high[k].x(), v.corners_high[k].y());
    }
    object.push_back(o);
    low.push_back(l);
    high.push_back(h);
  }
  cv::Mat k1, xi1, d1, k2, xi2, d2, rvec, tvec, idx;
  std::vector<cv::Mat> rvecs, tvecs;
  try {
    const double rms = cv::omnidir::stereoCalibrate(
        object, low, high, size, size, k1, xi1, d1, k2, xi2, d2, rvec, tvec, rvecs, tvecs, flags,
        cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 300, 1e-10), idx);
    std::printf("  cv::omnidir::stereoCalibrate (flags %d): rms %.4f px, %d of %zu pairs used\n",
                flags, rms, static_cast<int>(idx.total()), views.size());
    return cv::norm(tvec);
  } catch (const cv::Exception& e) {
    std::printf("  cv::omnidir::stereoCalibrate (flags %d) failed: %s\n", flags, e.what());
    return NAN;
  }
}

// cv::omnidir on the pairs of the render, ordered by the default's rig.
void run_omnidir(const Args& a, const StereoRig& rig, double truth) {
  const Sequence sequence = read_sequence(a.render);
  const std::vector<fs::path> low = sequence_images(sequence, 0),
                              high = sequence_images(sequence, 1);
  BoardPairs pairs =
      pipelines::detect_board_pairs(low, high, a.board, std::nullopt, std::nullopt, {});
  resolve_board_orders(rig.low, rig.high, std::nullopt, &pairs.views);
  const cv::Size size(pairs.first_low.cols, pairs.first_low.rows);
  auto pct = [truth](double b) { return 100.0 * (b - truth) / truth; };
  std::printf("%s: %zu of %zu pairs\n", a.render.string().c_str(), pairs.views.size(), low.size());
  const double omnidir = pct(omnidir_baseline_m(pairs.views, size, 0));
  const double omnidir_no_skew =
      pct(omnidir_baseline_m(pairs.views, size, cv::omnidir::CALIB_FIX_SKEW));
  std::printf(
      "baseline error: cv::omnidir::stereoCalibrate %+.4f %%, with CALIB_FIX_SKEW %+.4f %%\n",
      omnidir, omnidir_no_skew);
}

int run(const Args& a) {
  const double truth = true_baseline_m(a.render);
  const StereoRig rig = pipelines::read_stereo_calib(a.rig);
  std::printf("true baseline %.4f mm\n", truth * 1e3);
  if (a.omnidir) run_omnidir(a, rig, truth);
  const double ours = 100.0 * (rig.baseline_m() - truth) / truth;
  std::printf("baseline error: omni3d stereo-calibrate (default, no --calib-*) %+.4f %%\n", ours);
  if (a.max_pct >= 0 && !(std::abs(ours) <= a.max_pct)) {
    std::printf("CHECK MISSED: |%.4f| %% > %.4f %% (issue 26 part 3)\n", ours, a.max_pct);
    return 4;
  }
  return 0;
}

}  // namespace
}  // namespace omni3d

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  try {
    return omni3d::run(omni3d::parse(argc, argv));
  } catch (const std::exception& e) {
    std::cerr << "stereo_unseen: " << e.what() << "\n";
    return 2;
  }
}
