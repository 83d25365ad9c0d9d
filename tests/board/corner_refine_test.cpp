// Corner accuracy on noise-free renders: cornerSubPix in the raw image (refine_corners) against
// the gnomonic-patch refinement (refine_corners_gnomonic), both scored against the render's exact
// corner pixels. The paper's sensor at 1024 x 1024, 3 x 3 samples per pixel (box filter, as the
// Table 3 render), no blur; boards around the azimuth at several distances and elevations; only
// the tiles around the boards are rendered.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <random>

#include <opencv2/imgproc.hpp>

#include "../sim/test_scenes.h"
#include "omni3d/board/board_detect.h"
#include "omni3d/board/corner_refine.h"
#include "omni3d/image/mirror_circle.h"

namespace omni3d {
namespace {

using sim::testing::facing_board;
using sim::testing::mono_design;
using sim::testing::small_sensor;

struct Errors {
  double rms = 0, max = 0;
};

Errors errors(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  Errors e;
  for (size_t k = 0; k < a.size(); ++k) {
    const double d = (a[k] - b[k]).norm();
    e.rms += d * d;
    e.max = std::max(e.max, d);
  }
  e.rms = std::sqrt(e.rms / a.size());
  return e;
}

// Boards facing the sensor, one per {distance m, azimuth rad, elevation rad}, on `background`.
sim::Scene board_scene(const BoardSpec& board, double background,
                       const std::vector<std::array<double, 3>>& placements) {
  sim::CheckerboardPattern pattern;
  pattern.inner_cols = board.cols;
  pattern.inner_rows = board.rows;
  pattern.square = board.square_m;
  sim::Scene scene;
  scene.name = "boards";
  scene.background = background;
  scene.lighting.ambient = 1.0;
  for (const auto& [distance, azimuth, elevation] : placements) {
    const std::string name = "b" + std::to_string(scene.objects.size());
    scene.objects.push_back(facing_board(name, pattern, distance, azimuth, elevation));
  }
  return scene;
}

// The truth of every wholly visible board of `scene` in `spec`'s image, and that image rendered
// with `samples` x `samples` samples per pixel, only in tiles around those boards.
struct BoardRender {
  std::vector<std::vector<Eigen::Vector2d>> truths;
  cv::Mat gray;
};

BoardRender render_boards(const sim::Scene& scene, const sim::SensorSpec& spec, int corner_count,
                          int samples) {
  const sim::SensorDesign design = mono_design(spec);
  const sim::Renderer renderer(scene);
  const sim::FrameTruth truth = sim::frame_truth(renderer, scene, design, {0.0, Rigid3d()}, 0);
  sim::RenderOptions options;
  options.samples_per_axis = samples;
  options.threads = 2;
  BoardRender out;
  for (const sim::BoardSightTruth& board : truth.sensors[0].boards) {
    std::vector<Eigen::Vector2d> corners;
    cv::Rect box;
    for (const sim::CornerTruth& c : board.corners) {
      if (!c.visible) break;
      corners.push_back(c.pixel);
      const cv::Rect around(static_cast<int>(c.pixel.x()) - 24, static_cast<int>(c.pixel.y()) - 24,
                            49, 49);
      box = box.area() ? (box | around) : around;
    }
    if (static_cast<int>(corners.size()) != corner_count) continue;
    out.truths.push_back(corners);
    options.regions.push_back(box);
  }
  const sim::RenderedImage image =
      renderer.render(spec, design.sensors[0].rig_from_sensor, options);
  out.gray = to_gray_float(sim::finish_image(image, options, 1));
  return out;
}

// Every board's truth displaced by ~0.7 px (as a detector's start), then refined by `refine`.
template <typename Refine>
Errors refine_from_displaced(const std::vector<std::vector<Eigen::Vector2d>>& truths,
                             const Refine& refine) {
  std::vector<Eigen::Vector2d> all_refined, all_truth;
  for (const auto& truth : truths) {
    std::vector<Eigen::Vector2d> corners = truth;
    for (size_t k = 0; k < corners.size(); ++k) {
      const double angle = 0.7 * k;
      corners[k] += 0.7 * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    }
    refine(&corners);
    all_refined.insert(all_refined.end(), corners.begin(), corners.end());
    all_truth.insert(all_truth.end(), truth.begin(), truth.end());
  }
  return errors(all_refined, all_truth);
}

class CornerRefineOnRenders : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const sim::Scene scene = board_scene(
        kBoard, 0.3, {{0.45, 0.0, -0.3}, {0.6, 1.6, 0.1}, {0.4, 3.2, -0.6}, {0.8, -1.7, 0.25}});
    const sim::SensorSpec spec = small_sensor(1024);
    BoardRender render = render_boards(scene, spec, kBoard.corner_count(), 3);
    *truths_ = std::move(render.truths);
    *gray_ = std::move(render.gray);
    *exact_ = spec.make_sensor().unified_camera();
    *rim_px_ = spec.make_sensor().rim_image_radius_px();
  }

  template <typename Refine>
  Errors run(const Refine& refine) const {
    return refine_from_displaced(*truths_, refine);
  }

  static constexpr BoardSpec kBoard{9, 6, 0.04};
  static inline std::vector<std::vector<Eigen::Vector2d>>* truths_ =
      new std::vector<std::vector<Eigen::Vector2d>>;
  static inline cv::Mat* gray_ = new cv::Mat;
  static inline UnifiedCamera<double>* exact_ = new UnifiedCamera<double>;
  static inline double* rim_px_ = new double(0);
};

TEST_F(CornerRefineOnRenders, GnomonicPatchesBeatRawCornerSubPix) {
  ASSERT_GE(truths_->size(), 3u);
  const Errors raw =
      run([&](std::vector<Eigen::Vector2d>* c) { refine_corners(*gray_, kBoard, 7, c); });
  const Errors exact = run([&](std::vector<Eigen::Vector2d>* c) {
    const CornerRefineSummary s = refine_corners_gnomonic(*gray_, kBoard, *exact_, {}, c);
    EXPECT_EQ(s.kept + s.small, 0);
  });
  // The detector's approximate model (xi = 1, from the mirror circle), when no model is known.
  // (The image is rendered only around the boards, so the circle is the sensor's rim.)
  const MirrorCircle circle{Eigen::Vector2d(511.5, 511.5), *rim_px_, 0.0};
  const UnifiedCamera<double> approx = approximate_camera(circle, -0.3, true);
  const Errors approximate = run([&](std::vector<Eigen::Vector2d>* c) {
    const CornerRefineSummary s = refine_corners_gnomonic(*gray_, kBoard, approx, {}, c);
    EXPECT_EQ(s.kept + s.small, 0);
  });
  // cornerSubPix in the same patches.
  CornerRefineOptions subpix;
  subpix.fit = CornerFit::kCornerSubPix;
  const Errors patch_subpix = run([&](std::vector<Eigen::Vector2d>* c) {
    refine_corners_gnomonic(*gray_, kBoard, *exact_, subpix, c);
  });
  const int n = static_cast<int>(truths_->size()) * kBoard.corner_count();
  std::cout << "[ figure ] corner error vs exact pixels over " << n
            << " corners (1024x1024, 3x3 spp, no blur): raw cornerSubPix rms " << raw.rms << " max "
            << raw.max << " px; gnomonic patches + cornerSubPix rms " << patch_subpix.rms << " max "
            << patch_subpix.max << " px; gnomonic patches + symmetry fit, exact model: rms "
            << exact.rms << " max " << exact.max << " px, approximate model: rms "
            << approximate.rms << " max " << approximate.max << " px\n";
  EXPECT_LT(patch_subpix.rms, 0.6 * raw.rms);
  EXPECT_LT(exact.rms, 0.35 * raw.rms);
  EXPECT_LT(exact.max, 0.35 * raw.max);
  EXPECT_LT(approximate.rms, 0.35 * raw.rms);
  EXPECT_LT(approximate.max, 0.35 * raw.max);
}

// The default sampling (the raw image blurred once per corner, bicubic, the raw blur's curvature
// undone to first order) against the reference (Lanczos patches blurred in patch space): on the
// noise-free renders, exact and approximate models, the two agree corner by corner and score
// alike against the truth. Without the curvature's correction the raw blur raised the mean error
// of the degradation sweep's points by up to 0.019 px (docs/realdata.md, refinefast), ten times
// this test's tolerance.
TEST_F(CornerRefineOnRenders, TheBlurredRawWindowAgreesWithTheLanczosPatches) {
  ASSERT_GE(truths_->size(), 3u);
  const MirrorCircle circle{Eigen::Vector2d(511.5, 511.5), *rim_px_, 0.0};
  const UnifiedCamera<double> approx = approximate_camera(circle, -0.3, true);
  CornerRefineOptions reference;
  reference.interpolation = 4;
  for (const UnifiedCamera<double>* camera :
       {static_cast<const UnifiedCamera<double>*>(exact_), &approx}) {
    std::vector<Eigen::Vector2d> by_default, by_reference;
    const auto collect = [&](const CornerRefineOptions& options,
                             std::vector<Eigen::Vector2d>* all) {
      return run([&](std::vector<Eigen::Vector2d>* c) {
        const CornerRefineSummary s = refine_corners_gnomonic(*gray_, kBoard, *camera, options, c);
        EXPECT_EQ(s.kept + s.small, 0);
        all->insert(all->end(), c->begin(), c->end());
      });
    };
    const Errors fast = collect({}, &by_default), slow = collect(reference, &by_reference);
    const Errors apart = errors(by_default, by_reference);
    std::cout << "[ figure ] " << (camera == exact_ ? "exact" : "approximate")
              << " model: blurred raw window rms " << fast.rms << " max " << fast.max
              << " px; Lanczos patches rms " << slow.rms << " max " << slow.max << " px; apart rms "
              << apart.rms << " max " << apart.max << " px\n";
    EXPECT_LT(fast.rms, 1.1 * slow.rms);
    EXPECT_LT(fast.max, 1.2 * slow.max);
    EXPECT_LT(apart.rms, 0.001);
    EXPECT_LT(apart.max, 0.002);
  }
}

// A few starts off by more than cornerSubPix's window (as the quick search's corners at a board's
// end on tests/data/realdata MiniOmni): cornerSubPix refuses to run so far and leaves them;
// repair_grid_outliers refines them again from their neighbours' prediction, and touches no
// other corner.
TEST_F(CornerRefineOnRenders, OutlyingStartsAreRefinedAgainFromTheNeighboursPrediction) {
  ASSERT_GE(truths_->size(), 3u);
  const MirrorCircle circle{Eigen::Vector2d(511.5, 511.5), *rim_px_, 0.0};
  const UnifiedCamera<double> approx = approximate_camera(circle, -0.3, true);
  const std::vector<int> displaced = {0, kBoard.index(2, 4), kBoard.corner_count() - 1};
  int repaired = 0, clean_repaired = 0;
  double before_max = 0;
  std::vector<Eigen::Vector2d> all_repaired, all_plain, all_truth;
  for (const auto& truth : *truths_) {
    std::vector<Eigen::Vector2d> start = truth;
    for (int k : displaced) start[k] += Eigen::Vector2d(6.0, -4.5);  // 7.5 px off
    std::vector<Eigen::Vector2d> plain = start;
    refine_corners(*gray_, kBoard, 7, &plain);
    for (int k : displaced) before_max = std::max(before_max, (plain[k] - truth[k]).norm());
    std::vector<Eigen::Vector2d> fixed = plain;
    repaired += repair_grid_outliers(*gray_, kBoard, approx, 7, &fixed);
    for (size_t k = 0; k < fixed.size(); ++k) {
      if (std::find(displaced.begin(), displaced.end(), static_cast<int>(k)) == displaced.end()) {
        EXPECT_EQ(fixed[k], plain[k]) << "corner " << k << " is not an outlier";
      }
    }
    all_repaired.insert(all_repaired.end(), fixed.begin(), fixed.end());
    all_plain.insert(all_plain.end(), plain.begin(), plain.end());
    all_truth.insert(all_truth.end(), truth.begin(), truth.end());
    // The undisturbed grid: nothing to repair.
    std::vector<Eigen::Vector2d> clean = truth;
    refine_corners(*gray_, kBoard, 7, &clean);
    clean_repaired += repair_grid_outliers(*gray_, kBoard, approx, 7, &clean);
  }
  const Errors plain = errors(all_plain, all_truth), fixed = errors(all_repaired, all_truth);
  std::cout << "[ figure ] " << displaced.size() << " starts per board 7.5 px off: after "
            << "cornerSubPix max error " << plain.max << " px; after the repair rms " << fixed.rms
            << " max " << fixed.max << " px (" << repaired << " corners moved)\n";
  EXPECT_GT(before_max, 3.0);  // cornerSubPix alone leaves them
  EXPECT_EQ(repaired, static_cast<int>(displaced.size() * truths_->size()));
  EXPECT_EQ(clean_repaired, 0);
  EXPECT_LT(fixed.max, 0.5);
}

// A start in the middle of a square next to its corner (the quick search's corner (0, 0) of
// tests/data/realdata MiniOmni9, 7.4 px off with squares of 11 px): 0.71 of a spacing from its
// corner, farther than a corner found from the prediction may move from a real saddle (0.6 of a
// spacing, else it is another saddle), yet no saddle is there, so the repair takes the corner
// found (issue 26; it was kept, and that view's calibration rms was 0.76 px against SB's 0.32).
TEST_F(CornerRefineOnRenders, AStartInTheMiddleOfASquareIsRepaired) {
  ASSERT_GE(truths_->size(), 3u);
  const MirrorCircle circle{Eigen::Vector2d(511.5, 511.5), *rim_px_, 0.0};
  const UnifiedCamera<double> approx = approximate_camera(circle, -0.3, true);
  const int cols = kBoard.cols;
  const std::vector<int> displaced = {0, kBoard.index(2, 4), kBoard.index(kBoard.rows - 2, 0)};
  int repaired = 0;
  double worst = 0;
  for (const auto& truth : *truths_) {
    std::vector<Eigen::Vector2d> plain = truth;
    for (int k : displaced) {
      // The centre of the square between corners k, k + 1, k + cols and k + cols + 1.
      plain[k] = (truth[k] + truth[k + 1] + truth[k + cols] + truth[k + cols + 1]) / 4;
      const double spacing =
          std::min((truth[k + 1] - truth[k]).norm(), (truth[k + cols] - truth[k]).norm());
      EXPECT_GT((plain[k] - truth[k]).norm(), 0.6 * spacing) << "corner " << k;
    }
    std::vector<Eigen::Vector2d> fixed = plain;
    repaired += repair_grid_outliers(*gray_, kBoard, approx, 7, &fixed);
    for (size_t k = 0; k < fixed.size(); ++k) {
      if (std::find(displaced.begin(), displaced.end(), static_cast<int>(k)) == displaced.end()) {
        EXPECT_EQ(fixed[k], plain[k]) << "corner " << k << " is not an outlier";
      }
    }
    for (int k : displaced) worst = std::max(worst, (fixed[k] - truth[k]).norm());
  }
  std::cout << "[ figure ] " << displaced.size() << " starts per board in the middle of a "
            << "square: after the repair max error " << worst << " px (" << repaired
            << " corners moved)\n";
  EXPECT_EQ(repaired, static_cast<int>(displaced.size() * truths_->size()));
  EXPECT_LT(worst, 0.5);
}

// Issue 26: through a mirror OpenCV's classic detector now runs first, and its grid is kept only
// when repaired_grid_consistent (a render's classic grid had a corner 10 px off: CliStereo). A
// corner 0.71 of a spacing off, in the middle of a square, is repaired: the grid is kept, every
// corner within 0.5 px of the truth. A corner on its neighbour's saddle cannot be (the corner
// found from the prediction is another saddle's distance away from one): the grid is refused and
// left as it was, so the detector searches the views instead of refining a wrong corner.
TEST_F(CornerRefineOnRenders, AGridIsKeptOnlyWhenItsRepairLeavesNoCornerOff) {
  ASSERT_GE(truths_->size(), 3u);
  const MirrorCircle circle{Eigen::Vector2d(511.5, 511.5), *rim_px_, 0.0};
  const UnifiedCamera<double> approx = approximate_camera(circle, -0.3, true);
  const int cols = kBoard.cols, k = kBoard.index(2, 4);
  for (const auto& truth : *truths_) {
    std::vector<Eigen::Vector2d> grid = truth;
    EXPECT_TRUE(repaired_grid_consistent(*gray_, kBoard, approx, 7, &grid)) << "clean grid";
    grid = truth;
    grid[k] = (truth[k] + truth[k + 1] + truth[k + cols] + truth[k + cols + 1]) / 4;
    ASSERT_GT((grid[k] - truth[k]).norm(), 5.0);
    EXPECT_TRUE(repaired_grid_consistent(*gray_, kBoard, approx, 7, &grid));
    double worst = 0;
    for (size_t j = 0; j < grid.size(); ++j) worst = std::max(worst, (grid[j] - truth[j]).norm());
    EXPECT_LT(worst, 0.5);
    std::vector<Eigen::Vector2d> wrong = truth;
    wrong[k] = truth[k + 1];
    const std::vector<Eigen::Vector2d> given = wrong;
    EXPECT_FALSE(repaired_grid_consistent(*gray_, kBoard, approx, 7, &wrong));
    EXPECT_EQ(wrong, given);
  }
}

// Issue 26: under the detector's approximate model (xi = 1 from the mirror circle) a board line
// stays curved in the tangent plane of a mirror unlike ours (xi 0.85: a 20 mm, b 30 mm, rim
// 36 mm, focal 800 px, as scenarios/corners/designs/unseen_wide.yaml), and the curve biases the
// point-symmetry fit. Bending each patch along the parabolas through the neighbouring corners
// takes it out: close to the exact model's error. Rendered at 8 x 8 samples per pixel, since at
// 3 x 3 the render's own coverage error (about 0.02 px per corner) hides the difference.
TEST(CornerRefineBend, BentPatchesTakeOutTheApproximateModelsCurvature) {
  constexpr BoardSpec board{8, 6, 0.04};
  sim::SensorSpec spec;
  spec.mirror = HyperbolicMirror{0.020, 0.030, 0.036};
  spec.camera.fx = spec.camera.fy = 800.0;
  spec.camera.cx = spec.camera.cy = 511.5;
  spec.camera.width = spec.camera.height = 1024;
  spec.camera_body_radius = 0.015;
  const double deg = M_PI / 180;
  const sim::Scene scene = board_scene(
      board, 0.75, {{0.6, 0.0, -30 * deg}, {0.6, 2.1, -45 * deg}, {0.6, -2.1, -30 * deg}});
  const BoardRender render = render_boards(scene, spec, board.corner_count(), 8);
  ASSERT_EQ(render.truths.size(), 3u);
  const CatadioptricSensor sensor = spec.make_sensor();
  const MirrorCircle circle{Eigen::Vector2d(511.5, 511.5), sensor.rim_image_radius_px(), 1.0};
  const UnifiedCamera<double> approx = approximate_camera(circle, -0.3, true);
  const auto refined = [&](const UnifiedCamera<double>& camera, bool bend) {
    CornerRefineOptions options;
    options.bend_lines = bend;
    return refine_from_displaced(render.truths, [&](std::vector<Eigen::Vector2d>* c) {
      const CornerRefineSummary s = refine_corners_gnomonic(render.gray, board, camera, options, c);
      EXPECT_EQ(s.kept + s.small, 0);
    });
  };
  const Errors straight = refined(approx, false), bent = refined(approx, true);
  const Errors exact = refined(sensor.unified_camera(), false);
  std::cout << "[ figure ] corner error vs exact pixels, mirror unlike ours, 8x8 spp: approximate "
               "model, straight patches rms "
            << straight.rms << " max " << straight.max << " px; bent patches rms " << bent.rms
            << " max " << bent.max << " px; exact model, straight patches rms " << exact.rms
            << " max " << exact.max << " px\n";
  EXPECT_LT(bent.rms, 0.75 * straight.rms);
  EXPECT_LT(bent.rms, 1.25 * exact.rms);
  EXPECT_LT(bent.max, straight.max);
  // The reference sampling (Lanczos patches blurred in patch space) bent alike: the default's
  // coarse straight pass and its raw blur bend the patches as well.
  CornerRefineOptions reference;
  reference.interpolation = 4;
  const Errors reference_bent =
      refine_from_displaced(render.truths, [&](std::vector<Eigen::Vector2d>* c) {
        refine_corners_gnomonic(render.gray, board, approx, reference, c);
      });
  std::cout << "[ figure ] bent patches, reference sampling: rms " << reference_bent.rms << " max "
            << reference_bent.max << " px\n";
  EXPECT_LT(bent.rms, 1.1 * reference_bent.rms);
}

// A grid that is quadratic in (col, row), as a board's image is to second order.
std::vector<Eigen::Vector2d> quadratic_grid(const BoardSpec& board) {
  std::vector<Eigen::Vector2d> grid;
  for (int r = 0; r < board.rows; ++r) {
    for (int c = 0; c < board.cols; ++c) {
      grid.emplace_back(300 + 20.5 * c - 3.1 * r + 0.21 * c * c - 0.13 * c * r,
                        420 + 2.2 * c + 18.7 * r + 0.07 * r * r + 0.11 * c * r);
    }
  }
  return grid;
}

TEST(GridRoughness, ZeroOnQuadraticGridsFortySigmaSquaredWithNoise) {
  const BoardSpec board{9, 6, 0.04};
  EXPECT_LT(grid_roughness(board, quadratic_grid(board)), 1e-18);
  // Independent errors of sigma per axis: each third difference has variance 20 sigma^2 per axis.
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.1);
  double sum = 0;
  const int boards = 400;
  for (int b = 0; b < boards; ++b) {
    std::vector<Eigen::Vector2d> grid = quadratic_grid(board);
    for (Eigen::Vector2d& p : grid) p += Eigen::Vector2d(noise(rng), noise(rng));
    sum += grid_roughness(board, grid);
  }
  EXPECT_NEAR(sum / boards, 40 * 0.01, 0.02);
}

TEST(GridRoughness, TheSmootherGridIsChosenAndTiesKeepTheFirst) {
  const BoardSpec board{7, 6, 0.03};
  std::vector<Eigen::Vector2d> clean = quadratic_grid(board), noisy = clean;
  // An error that alternates with the corners' colour polarity (as an illumination gradient
  // biases a point-symmetry fit): invisible to a smooth fit, plain in the third differences.
  for (int r = 0; r < board.rows; ++r) {
    for (int c = 0; c < board.cols; ++c) {
      noisy[board.index(r, c)] += Eigen::Vector2d(0.05, -0.05) * ((r + c) % 2 ? 1 : -1);
    }
  }
  EXPECT_GT(grid_roughness(board, noisy), 100 * grid_roughness(board, clean) + 1e-6);
  std::vector<Eigen::Vector2d> chosen = noisy;
  EXPECT_TRUE(choose_smoother_grid(board, clean, &chosen));
  EXPECT_EQ(chosen, clean);
  EXPECT_FALSE(choose_smoother_grid(board, noisy, &chosen));
  EXPECT_EQ(chosen, clean);
  EXPECT_FALSE(choose_smoother_grid(board, clean, &chosen));  // a tie keeps the first
}

// A smooth image (two sinusoids, periods 7 and 11 pixels) and a patch-like map over it: 1.5
// points per pixel, rotated and slightly curved, centred at (cx, cy).
double smooth_image_at(double x, double y) {
  return 0.5 + 0.2 * std::sin(0.9 * x + 0.3 * y) + 0.2 * std::cos(0.5 * x - 0.4 * y);
}
void patch_like_map(double cx, double cy, cv::Mat* map_x, cv::Mat* map_y) {
  map_x->create(53, 53, CV_32F);
  map_y->create(53, 53, CV_32F);
  for (int y = 0; y < 53; ++y) {
    for (int x = 0; x < 53; ++x) {
      const double u = (x - 26) / 1.5, v = (y - 26) / 1.5;
      map_x->at<float>(y, x) = static_cast<float>(cx + 0.96 * u - 0.28 * v + 0.004 * u * v);
      map_y->at<float>(y, x) = static_cast<float>(cy + 0.28 * u + 0.96 * v + 0.003 * u * u);
    }
  }
}

TEST(ResampleLanczos4, CloserToASmoothImageThanCvRemapsLanczos) {
  cv::Mat gray(240, 320, CV_32F);
  for (int y = 0; y < gray.rows; ++y) {
    for (int x = 0; x < gray.cols; ++x) gray.at<float>(y, x) = smooth_image_at(x, y);
  }
  double ours = 0, opencv = 0, largest_gap = 0;
  int points = 0;
  for (const auto& [cx, cy] : {std::pair{60.3, 50.7}, {160.55, 120.1}, {250.9, 180.45}}) {
    cv::Mat map_x, map_y, resampled, reference;
    patch_like_map(cx, cy, &map_x, &map_y);
    ASSERT_TRUE(resample_lanczos4(gray, map_x, map_y, &resampled));
    cv::remap(gray, reference, map_x, map_y, cv::INTER_LANCZOS4, cv::BORDER_REPLICATE);
    for (int y = 0; y < 53; ++y) {
      for (int x = 0; x < 53; ++x) {
        const double truth = smooth_image_at(map_x.at<float>(y, x), map_y.at<float>(y, x));
        ours += std::pow(resampled.at<float>(y, x) - truth, 2);
        opencv += std::pow(reference.at<float>(y, x) - truth, 2);
        largest_gap = std::max(
            largest_gap, std::abs(double{resampled.at<float>(y, x)} - reference.at<float>(y, x)));
        ++points;
      }
    }
  }
  // The same kernel, but the coordinates at 1/1024 pixel instead of cv::remap's 1/32.
  EXPECT_LT(std::sqrt(ours / points), 0.7 * std::sqrt(opencv / points));
  EXPECT_LT(largest_gap, 0.02);
  EXPECT_GT(largest_gap, 1e-4);  // not cv::remap itself
}

TEST(ResampleLanczos4, KeepsAConstantAndRefusesTapsOffTheImage) {
  const cv::Mat gray(100, 120, CV_32F, cv::Scalar(0.3));
  cv::Mat map_x, map_y, resampled;
  patch_like_map(60.2, 50.8, &map_x, &map_y);
  ASSERT_TRUE(resample_lanczos4(gray, map_x, map_y, &resampled));
  double lowest = 1, highest = 0;
  cv::minMaxLoc(resampled, &lowest, &highest);
  EXPECT_NEAR(lowest, 0.3, 1e-6);
  EXPECT_NEAR(highest, 0.3, 1e-6);
  // The map reaches x = 60.2 - 26 / 1.5 - 3 taps < 42 < 45: inside; moved to x = 20: outside.
  patch_like_map(20.0, 50.8, &map_x, &map_y);
  EXPECT_FALSE(resample_lanczos4(gray, map_x, map_y, &resampled));
  patch_like_map(60.2, 88.0, &map_x, &map_y);
  EXPECT_FALSE(resample_lanczos4(gray, map_x, map_y, &resampled));
}

}  // namespace
}  // namespace omni3d
