#include "omni3d/board/board_pose.h"

#include <gtest/gtest.h>

#include "omni3d/io/error.h"
#include "synthetic.h"

namespace omni3d {
namespace {

const BoardSpec kBoard{8, 6, 0.04};

TEST(BoardSpec, PointsAreRowMajorFromTheFirstInnerCorner) {
  const std::vector<Eigen::Vector3d> points = kBoard.points();
  ASSERT_EQ(points.size(), 48u);
  EXPECT_EQ(points[0], Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(points[1], Eigen::Vector3d(0.04, 0, 0));
  EXPECT_NEAR((points[kBoard.index(1, 0)] - Eigen::Vector3d(0, 0.04, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((points[47] - Eigen::Vector3d(0.28, 0.20, 0)).norm(), 0, 1e-15);
}

// The sampled poses keep to their ranges, and the board faces the sensor with its printed side.
TEST(PoseSampling, BoardsStayInTheirRangesFacingTheSensor) {
  const PoseSampling s{0.5, 1.0, -0.2, 0.4, 0.3};
  std::mt19937 rng(7), same(7);
  const Eigen::Vector3d middle(3.5 * 0.04, 2.5 * 0.04, 0);
  double largest_tilt = 0, lowest_zs = 1, highest_zs = -1;
  for (int i = 0; i < 500; ++i) {
    const Rigid3d pose = sample_sensor_from_board(rng, kBoard, s);
    EXPECT_EQ(pose.translation, sample_sensor_from_board(same, kBoard, s).translation);
    const Eigen::Vector3d centre = pose * middle;
    EXPECT_GE(centre.norm(), s.distance_min - 1e-12);
    EXPECT_LE(centre.norm(), s.distance_max + 1e-12);
    const double zs = centre.normalized().z();
    EXPECT_GE(zs, s.zs_min - 1e-12);
    EXPECT_LE(zs, s.zs_max + 1e-12);
    lowest_zs = std::min(lowest_zs, zs), highest_zs = std::max(highest_zs, zs);
    // The board's z axis points away from the sensor, within the two tilts.
    const double tilt =
        std::acos((pose.rotation * Eigen::Vector3d::UnitZ()).dot(centre.normalized()));
    EXPECT_LE(tilt, 2 * s.max_tilt + 1e-9);
    largest_tilt = std::max(largest_tilt, tilt);
  }
  EXPECT_GT(largest_tilt, s.max_tilt);  // both tilts are drawn
  EXPECT_LT(lowest_zs, -0.15);
  EXPECT_GT(highest_zs, 0.35);
}

TEST(BoardSpec, ParsesSizeAndRejectsBadText) {
  const BoardSpec board = parse_board_size("9x7", 0.025, "--board");
  EXPECT_EQ(board.cols, 9);
  EXPECT_EQ(board.rows, 7);
  EXPECT_THROW(parse_board_size("9by7", 0.025, "--board"), InputError);
  EXPECT_THROW(parse_board_size("9x", 0.025, "--board"), InputError);
  EXPECT_THROW(parse_board_size("1x7", 0.025, "--board"), InputError);
  EXPECT_THROW(parse_board_size("9x7", -1.0, "--square"), InputError);
}

TEST(BoardPose, NoiseFreeRecoversEveryPoseExactly) {
  const UnifiedCamera<double> camera = testing::distorted_test_camera();
  std::mt19937 rng(11);
  int tested = 0;
  for (int i = 0; i < 40; ++i) {
    const Rigid3d truth = testing::random_board_pose(rng, kBoard);
    std::vector<Eigen::Vector2d> corners;
    if (!testing::project_board(camera, truth, kBoard, &corners)) continue;
    BoardPoseReport report;
    const Rigid3d estimate = estimate_board_pose(camera, corners, kBoard.points(), {}, &report);
    EXPECT_LT(rotation_angle_between(estimate, truth), 1e-9) << i;
    EXPECT_LT((estimate.translation - truth.translation).norm(), 1e-9) << i;
    EXPECT_LT(report.rms_px, 1e-7) << i;
    // The linear start alone is exact on exact bearings.
    EXPECT_LT(report.initial_rms_px, 1e-5) << i;
    ++tested;
  }
  EXPECT_GE(tested, 35);
}

TEST(BoardPose, NoisyCornersGiveAnAccuratePoseAndAnHonestRms) {
  const UnifiedCamera<double> camera = testing::distorted_test_camera();
  std::mt19937 rng(12);
  double worst_angle = 0, worst_translation = 0;
  for (int i = 0; i < 30; ++i) {
    const Rigid3d truth = testing::random_board_pose(rng, kBoard);
    std::vector<Eigen::Vector2d> corners;
    if (!testing::project_board(camera, truth, kBoard, &corners)) continue;
    testing::add_pixel_noise(rng, 0.3, &corners);
    BoardPoseReport report;
    const Rigid3d estimate = estimate_board_pose(camera, corners, kBoard.points(), {}, &report);
    // Refinement never makes the fit worse than the linear start, and the residual is noise-sized:
    // rms of the 2-D residual norm = 0.3 sqrt(2 (2n - 6) / 2n) = 0.41 px for n = 48, +-0.03.
    EXPECT_LE(report.rms_px, report.initial_rms_px + 1e-12);
    EXPECT_GT(report.rms_px, 0.32);
    EXPECT_LT(report.rms_px, 0.52);
    worst_angle = std::max(worst_angle, rotation_angle_between(estimate, truth));
    worst_translation =
        std::max(worst_translation,
                 (estimate.translation - truth.translation).norm() / truth.translation.norm());
  }
  EXPECT_LT(worst_angle, 2.0 * M_PI / 180);
  EXPECT_LT(worst_translation, 0.03);
}

TEST(BoardPose, RejectsBadInput) {
  const UnifiedCamera<double> camera = testing::distorted_test_camera();
  std::mt19937 rng(13);
  const Rigid3d truth = testing::random_board_pose(rng, kBoard);
  std::vector<Eigen::Vector2d> corners;
  ASSERT_TRUE(testing::project_board(camera, truth, kBoard, &corners));
  std::vector<Eigen::Vector3d> points = kBoard.points();
  // Mismatched sizes, too few points, non-planar points, collinear points.
  EXPECT_THROW(estimate_board_pose(camera, {corners.begin(), corners.end() - 1}, points),
               EstimationError);
  EXPECT_THROW(estimate_board_pose(camera, {corners.begin(), corners.begin() + 3},
                                   {points.begin(), points.begin() + 3}),
               EstimationError);
  std::vector<Eigen::Vector3d> lifted = points;
  lifted[5].z() = 0.01;
  EXPECT_THROW(estimate_board_pose(camera, corners, lifted), EstimationError);
  EXPECT_THROW(estimate_board_pose(camera, {corners.begin(), corners.begin() + 8},
                                   {points.begin(), points.begin() + 8}),
               EstimationError);
}

// local_sphere_homography is sphere_homography's minimiser: on each corner's 5 x 5 neighbourhood of
// a board (as board_detect's neighbour_deviations takes it: 8 to 24 corners, noise-free and with
// 0.3 px of noise) both predict the corner left out within 1e-8 px, with the same sign; on
// collinear points it throws as sphere_homography does.
TEST(BoardPose, TheLocalHomographyIsTheSphereHomographysMinimiser) {
  const UnifiedCamera<double> camera = testing::distorted_test_camera();
  std::mt19937 rng(14);
  const std::vector<Eigen::Vector3d> points = kBoard.points();
  int compared = 0;
  for (int i = 0; i < 20; ++i) {
    const Rigid3d truth = testing::random_board_pose(rng, kBoard);
    std::vector<Eigen::Vector2d> corners;
    if (!testing::project_board(camera, truth, kBoard, &corners)) continue;
    if (i % 2) testing::add_pixel_noise(rng, 0.3, &corners);
    for (int r = 0; r < kBoard.rows; ++r) {
      for (int c = 0; c < kBoard.cols; ++c) {
        std::vector<Eigen::Vector3d> near_bearings, near_points;
        for (int rr = std::max(0, r - 2); rr <= std::min(kBoard.rows - 1, r + 2); ++rr) {
          for (int cc = std::max(0, c - 2); cc <= std::min(kBoard.cols - 1, c + 2); ++cc) {
            Eigen::Vector3d bearing;
            if ((rr == r && cc == c) || !camera.lift(corners[kBoard.index(rr, cc)], &bearing)) {
              continue;
            }
            near_bearings.push_back(bearing);
            near_points.push_back(points[kBoard.index(rr, cc)]);
          }
        }
        const Eigen::Vector3d p(points[kBoard.index(r, c)].x(), points[kBoard.index(r, c)].y(), 1);
        Eigen::Vector2d expected, got;
        ASSERT_TRUE(camera.project(sphere_homography(near_bearings, near_points) * p, &expected));
        ASSERT_TRUE(camera.project(local_sphere_homography(near_bearings, near_points) * p, &got));
        EXPECT_LT((got - expected).norm(), 1e-8) << i << " " << r << " " << c;
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 15 * kBoard.corner_count());
  const std::vector<Eigen::Vector3d> line = {{0, 0, 0}, {0.04, 0, 0}, {0.08, 0, 0}, {0.12, 0, 0}};
  const std::vector<Eigen::Vector3d> rays = {{0, 0, 1}, {0.1, 0, 1}, {0.2, 0, 1}, {0.3, 0, 1}};
  EXPECT_THROW(sphere_homography(rays, line), EstimationError);
  EXPECT_THROW(local_sphere_homography(rays, line), EstimationError);
}

}  // namespace
}  // namespace omni3d
