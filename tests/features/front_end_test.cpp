// The front end: features only inside the mirror disc (searched in its window), nothing (and no
// crash) on a blank image, SIFT at the image's resolution placed as OpenCV places it, the 8-bit
// conversion, stereo matches gated by eq 16 and triangulated exactly, temporal matches mutual.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "../slam/synthetic_track.h"
#include "omni3d/features/features.h"
#include "omni3d/features/stereo_matching.h"
#include "omni3d/features/temporal_matching.h"
#include "omni3d/geometry/essential.h"
#include "omni3d/image/mirror_circle.h"

namespace omni3d {
namespace {

cv::Mat textured_image(int size, std::uint64_t seed) {
  cv::Mat img(size, size, CV_8U, cv::Scalar(128));
  cv::RNG rng(seed);
  for (int i = 0; i < 400; ++i) {
    cv::circle(img, cv::Point(rng.uniform(0, size), rng.uniform(0, size)), rng.uniform(3, 15),
               cv::Scalar(rng.uniform(0, 255)), cv::FILLED);
  }
  return img;
}

TEST(FrontEnd, SiftFeaturesStayInsideTheMirrorDisc) {
  const cv::Mat img = textured_image(512, 1);
  const cv::Mat mask = disc_mask(512, 512, {256, 256}, 150);
  const UnifiedCamera<double> camera = UnifiedCamera<double>::ideal(0.96, 220, -220, 255.5, 255.5);
  for (FeatureType type : {FeatureType::kSift, FeatureType::kOrb, FeatureType::kAkaze}) {
    FeatureOptions options;
    options.type = type;
    const SensorFeatures f = FeatureDetector(options).detect(img, mask, camera);
    EXPECT_GT(f.size(), 50) << to_string(type);
    EXPECT_EQ(f.descriptors.rows, f.size());
    for (const cv::KeyPoint& k : f.keypoints) {
      EXPECT_LE(std::hypot(k.pt.x - 256, k.pt.y - 256), 151.0) << to_string(type);
    }
  }
}

TEST(FrontEnd, FeaturesOfAnOffCentreDiscAreFoundInItsWindowAndPlacedInTheImage) {
  const cv::Mat img = textured_image(512, 2);
  const cv::Mat mask = disc_mask(512, 512, {140, 330}, 100);
  const UnifiedCamera<double> camera = UnifiedCamera<double>::ideal(0.96, 220, -220, 255.5, 255.5);
  for (const bool upsample : {false, true}) {
    FeatureOptions options;
    options.sift_upsample = upsample;
    const SensorFeatures f = FeatureDetector(options).detect(img, mask, camera);
    EXPECT_GT(f.size(), 50) << upsample;
    for (const cv::KeyPoint& k : f.keypoints) {
      EXPECT_LE(std::hypot(k.pt.x - 140, k.pt.y - 330), 101.0) << upsample;
    }
  }
  const cv::Mat empty_disc(512, 512, CV_8U, cv::Scalar(0));
  EXPECT_EQ(FeatureDetector(FeatureOptions{}).detect(img, empty_disc, camera).size(), 0);
  EXPECT_THROW(
      FeatureDetector(FeatureOptions{}).detect(img, disc_mask(256, 256, {128, 128}, 50), camera),
      std::invalid_argument);
}

// SIFT at the image's resolution (the halved image doubled back by OpenCV) finds a round blob at
// its centre: a convention error of the halving would shift every keypoint by half a pixel or
// more (OpenCV's own doubling of the whole image places them a quarter pixel off).
TEST(FrontEnd, SiftAtTheImageResolutionFindsRoundBlobsAtTheirCentres) {
  cv::Mat img(512, 512, CV_8U, cv::Scalar(40));
  cv::RNG rng(3);
  std::vector<cv::Point> centres;
  for (int y = 32; y < 500; y += 40) {
    for (int x = 32; x < 500; x += 40) {
      centres.emplace_back(x + rng.uniform(-6, 7), y + rng.uniform(-6, 7));
      cv::circle(img, centres.back(), rng.uniform(3, 7), cv::Scalar(220), cv::FILLED);
    }
  }
  const UnifiedCamera<double> camera = UnifiedCamera<double>::ideal(0.96, 220, -220, 255.5, 255.5);
  const SensorFeatures f = FeatureDetector(FeatureOptions{}).detect(img, cv::Mat(), camera);
  std::vector<double> dx, dy;
  for (const cv::KeyPoint& k : f.keypoints) {
    for (const cv::Point& c : centres) {
      if (std::hypot(k.pt.x - c.x, k.pt.y - c.y) < 2.0) {
        dx.push_back(k.pt.x - c.x);
        dy.push_back(k.pt.y - c.y);
      }
    }
  }
  ASSERT_GT(dx.size(), centres.size() / 2);
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  EXPECT_LT(std::abs(median(dx)), 0.1);
  EXPECT_LT(std::abs(median(dy)), 0.1);
}

TEST(FrontEnd, Gray8OfAnIntegerImageIsToGrayFloatsScaling) {
  cv::Mat img16(300, 400, CV_16U);
  cv::RNG(9).fill(img16, cv::RNG::UNIFORM, 0, 40000);
  cv::Mat img8;
  img16.convertTo(img8, CV_8U, 1.0 / 200);
  for (const cv::Mat& img : {img16, img8}) {
    cv::Mat reference;
    to_gray_float(img).convertTo(reference, CV_8U, 255.0);
    const cv::Mat ours = to_gray8(img);
    ASSERT_EQ(ours.type(), CV_8U);
    EXPECT_LE(cv::norm(ours, reference, cv::NORM_INF), 1.0);  // rounding of float vs double
    EXPECT_GT(cv::countNonZero(ours == 255), 0);              // the 99.5th percentile is white
  }
  cv::Mat black(10, 10, CV_16U, cv::Scalar(0));
  EXPECT_EQ(cv::countNonZero(to_gray8(black)), 0);
}

TEST(FrontEnd, BlankImageGivesNoFeaturesAndNoMatches) {
  const cv::Mat blank(256, 256, CV_8U, cv::Scalar(90));
  const UnifiedCamera<double> camera = UnifiedCamera<double>::ideal(0.96, 110, -110, 127.5, 127.5);
  const SensorFeatures f = FeatureDetector(FeatureOptions{}).detect(blank, cv::Mat(), camera);
  EXPECT_EQ(f.size(), 0);
  EXPECT_TRUE(match_stereo(f, f, testing::synthetic_rig().high_from_low, cv::NORM_L2, {}).empty());
  EXPECT_TRUE(match_temporal(f, f, cv::NORM_L2, 0.8).empty());
}

TEST(FrontEnd, StereoMatchesAreTheTrueOnesTriangulatedExactly) {
  std::mt19937_64 rng(41);
  const StereoRig rig = testing::synthetic_rig();
  const testing::SyntheticLandmarks lm = testing::make_landmarks(rng, 800);
  const Rigid3d world_from_low(Eigen::Quaterniond::Identity(), Eigen::Vector3d(5, 0, 0));
  const FrameFeatures f = testing::observe_frame(rig, world_from_low, lm);
  const StereoMatches m = match_stereo(f.low, f.high, rig.high_from_low, cv::NORM_L2, {});
  ASSERT_GT(m.size(), 200u);
  for (const StereoMatch& s : m) {
    // Same landmark: identical descriptors.
    EXPECT_EQ(cv::norm(f.low.descriptors.row(s.low), f.high.descriptors.row(s.high)), 0.0);
    double best = 1e9;
    for (const Eigen::Vector3d& p : lm.points_in_world) {
      best = std::min(best, (world_from_low * s.point_in_low - p).norm());
    }
    EXPECT_LT(best, 1e-3 * s.point_in_low.norm());  // float pixels limit the depth, not the method
  }
}

TEST(FrontEnd, TheEpipolarGateRejectsAnIdenticalDescriptorOffTheEpipolarPlane) {
  std::mt19937_64 rng(42);
  const StereoRig rig = testing::synthetic_rig();
  const testing::SyntheticLandmarks lm = testing::make_landmarks(rng, 300);
  FrameFeatures f = testing::observe_frame(rig, Rigid3d(), lm);
  const std::size_t before = match_stereo(f.low, f.high, rig.high_from_low, cv::NORM_L2, {}).size();
  // Rotate every high bearing by 2 degrees about the vertical: descriptors still agree, geometry
  // does not.
  for (Eigen::Vector3d& b : f.high.bearings)
    b = Eigen::AngleAxisd(0.035, Eigen::Vector3d::UnitZ()) * b;
  const std::size_t after = match_stereo(f.low, f.high, rig.high_from_low, cv::NORM_L2, {}).size();
  EXPECT_GT(before, 100u);
  EXPECT_LT(after, before / 10);
}

TEST(FrontEnd, TemporalMatchesAreMutualAndPassTheRatioTest) {
  std::mt19937_64 rng(43);
  const StereoRig rig = testing::synthetic_rig();
  const testing::SyntheticLandmarks lm = testing::make_landmarks(rng, 500);
  const FrameFeatures a = testing::observe_frame(rig, Rigid3d(), lm);
  const FrameFeatures b = testing::observe_frame(
      rig, Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.5, 0, 0)), lm);
  const std::vector<FeatureMatch> m = match_temporal(a.low, b.low, cv::NORM_L2, 0.8);
  ASSERT_GT(m.size(), 100u);
  for (const FeatureMatch& fm : m) {
    EXPECT_EQ(cv::norm(a.low.descriptors.row(fm.previous), b.low.descriptors.row(fm.current)), 0.0);
  }
}

// The reference: cv::BFMatcher's masked knnMatch in both directions, as the matcher did first.
std::vector<std::pair<int, int>> brute_force_mutual(const cv::Mat& query, const cv::Mat& train,
                                                    int norm_type, double ratio,
                                                    const cv::Mat& mask) {
  auto best = [&](const cv::Mat& q, const cv::Mat& t, const cv::Mat& m) {
    std::vector<std::vector<cv::DMatch>> knn;
    cv::BFMatcher(norm_type).knnMatch(q, t, knn, 2, m, false);
    std::vector<int> out(q.rows, -1);
    for (const std::vector<cv::DMatch>& k : knn) {
      if (!k.empty() && (k.size() == 1 || k[0].distance < ratio * k[1].distance)) {
        out[k[0].queryIdx] = k[0].trainIdx;
      }
    }
    return out;
  };
  const std::vector<int> forward = best(query, train, mask);
  const std::vector<int> backward = best(train, query, mask.empty() ? mask : cv::Mat(mask.t()));
  std::vector<std::pair<int, int>> matches;
  for (int i = 0; i < query.rows; ++i) {
    if (forward[i] >= 0 && backward[forward[i]] == i) matches.emplace_back(i, forward[i]);
  }
  return matches;
}

// SIFT's descriptors (whole numbers 0..255 in floats) take the matrix-product distances: the
// matches are still cv::BFMatcher's, exactly.
TEST(FrontEnd, MutualRatioMatchesOfWholeByteDescriptorsAreOpenCVsBruteForceOnes) {
  cv::RNG rng(8);
  cv::Mat base(400, 128, CV_32F);
  rng.fill(base, cv::RNG::UNIFORM, 0, 256);
  cv::Mat query = base.rowRange(0, 350).clone(), train = base.rowRange(50, 400).clone();
  cv::Mat noise(train.size(), CV_32F);
  rng.fill(noise, cv::RNG::NORMAL, 0, 20);
  train = cv::min(cv::max(train + noise, 0), 255);
  for (cv::Mat* d : {&query, &train}) {
    for (int r = 0; r < d->rows; ++r) {
      for (int c = 0; c < d->cols; ++c) d->at<float>(r, c) = std::floor(d->at<float>(r, c));
    }
  }
  const auto ours = mutual_ratio_matches(query, train, cv::NORM_L2, 0.8);
  EXPECT_GT(ours.size(), 200u);
  EXPECT_EQ(ours, brute_force_mutual(query, train, cv::NORM_L2, 0.8, cv::Mat()));
}

TEST(FrontEnd, MutualRatioMatchesAreOpenCVsBruteForceOnes) {
  cv::RNG rng(7);
  for (const int norm : {cv::NORM_L2, cv::NORM_HAMMING}) {
    // Noisy copies of a shared set of descriptors, so that many pairs pass the ratio test.
    cv::Mat base(300, norm == cv::NORM_L2 ? 128 : 32, norm == cv::NORM_L2 ? CV_32F : CV_8U);
    rng.fill(base, cv::RNG::UNIFORM, 0, norm == cv::NORM_L2 ? 1 : 256);
    cv::Mat query = base.rowRange(0, 250).clone(), train = base.rowRange(40, 300).clone();
    cv::Mat noise(train.size(), train.type());
    if (norm == cv::NORM_L2) {
      rng.fill(noise, cv::RNG::NORMAL, 0, 0.1);
      train += noise;
    } else {
      for (int r = 0; r < train.rows; ++r) train.at<uchar>(r, r % train.cols) ^= 0x5a;
    }
    cv::Mat band(query.rows, train.rows, CV_8U);
    rng.fill(band, cv::RNG::UNIFORM, 0, 2);  // about half of the pairs allowed
    for (const cv::Mat& mask : {cv::Mat(), band}) {
      const auto ours = mutual_ratio_matches(query, train, norm, 0.8, mask);
      EXPECT_GT(ours.size(), 50u);
      EXPECT_EQ(ours, brute_force_mutual(query, train, norm, 0.8, mask));
    }
  }
}

cv::Mat random_whole_bytes(int rows, cv::RNG& rng) {
  cv::Mat d(rows, 128, CV_32F);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < 128; ++c) d.at<float>(r, c) = static_cast<float>(rng.uniform(0, 256));
  }
  return d;
}

// A query feature with two nearly as near train features fails the ratio test wherever the two sit
// (the same block of 16, neighbouring ones, the last, partial one): distances 10 and sqrt(104); and
// the reverse, two query features nearly as near one train feature. The rest are random, far.
TEST(FrontEnd, AnAmbiguousNearestFailsTheRatioTestWhereverTheTwoCandidatesSit) {
  cv::RNG rng(21);
  const int n = 70;  // 4 whole blocks of 16 and 6 more
  for (const auto& [a, b] : {std::pair{0, 1}, {0, 16}, {5, 37}, {17, 66}, {64, 69}, {69, 2}}) {
    for (const bool reverse : {false, true}) {
      cv::Mat query = random_whole_bytes(n, rng), train = random_whole_bytes(n, rng);
      cv::Mat& pair_side = reverse ? query : train;
      cv::Mat& single_side = reverse ? train : query;
      pair_side.row(a).copyTo(single_side.row(40));
      pair_side.row(a).copyTo(pair_side.row(b));
      pair_side.at<float>(b, 3) = pair_side.at<float>(a, 3) < 128 ? pair_side.at<float>(a, 3) + 2
                                                                  : pair_side.at<float>(a, 3) - 2;
      single_side.at<float>(40, 7) = single_side.at<float>(40, 7) < 128
                                         ? single_side.at<float>(40, 7) + 10
                                         : single_side.at<float>(40, 7) - 10;
      const auto expected = brute_force_mutual(query, train, cv::NORM_L2, 0.8, cv::Mat());
      for (const auto& m : expected) EXPECT_NE(reverse ? m.second : m.first, 40);
      EXPECT_EQ(mutual_ratio_matches(query, train, cv::NORM_L2, 0.8), expected) << a << " " << b;
      std::vector<int> all(n);
      for (int i = 0; i < n; ++i) all[i] = i;
      EXPECT_EQ(mutual_ratio_matches_of(query, all, train, cv::NORM_L2, 0.8), expected)
          << a << " " << b;
    }
  }
}

// A mask that allows one train feature per query feature, a permutation: every pair is a match
// (a lone candidate passes), wherever it sits in the mask's row (its first and last byte, either
// side of eight-byte words).
TEST(FrontEnd, AMaskOfOneCandidatePerFeatureMatchesEachPairWhereverItSits) {
  cv::RNG rng(22);
  const int n = 37;
  const cv::Mat query = random_whole_bytes(n, rng), train = random_whole_bytes(n, rng);
  cv::Mat mask(n, n, CV_8U, cv::Scalar(0));
  std::vector<std::pair<int, int>> expected;
  for (int i = 0; i < n; ++i) {
    const int j = (i * 5 + 3) % n;
    mask.at<uchar>(i, j) = 1;
    expected.emplace_back(i, j);
  }
  EXPECT_EQ(mutual_ratio_matches(query, train, cv::NORM_L2, 0.8, mask), expected);
}

SensorFeatures random_bearings(int n, std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  SensorFeatures f;
  f.keypoints.resize(n);
  for (int i = 0; i < n; ++i)
    f.bearings.push_back(Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized());
  return f;
}

// The candidates of every kernel are eq 16's gate as first written (Eigen's dot product of the
// plane's normal and the bearing), for counts that end inside and on an 8-lane register.
TEST(FrontEnd, EveryKernelsEpipolarCandidatesAreTheGateAsWritten) {
  std::mt19937_64 rng(23);
  const Rigid3d high_from_low(
      Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d(1, 2, 3).normalized())),
      Eigen::Vector3d(0.01, -0.02, 0.1));
  const double max_angle = 0.2;  // wide: many pairs either side of the gate
  for (const int n : {1, 7, 8, 9, 333}) {
    const SensorFeatures low = random_bearings(40, rng), high = random_bearings(n, rng);
    const Eigen::Matrix3d e = essential_from_pose(high_from_low);
    cv::Mat expected(low.size(), high.size(), CV_8U);
    for (int i = 0; i < low.size(); ++i) {
      const Eigen::Vector3d normal = (e * low.bearings[i]).normalized();
      for (int j = 0; j < high.size(); ++j) {
        expected.at<uchar>(i, j) = std::abs(normal.dot(high.bearings[j])) <= std::sin(max_angle);
      }
    }
    const int allowed = cv::countNonZero(expected);
    EXPECT_GT(allowed, 0);
    EXPECT_LT(allowed, expected.total());
    for (const DistanceKernel k : available_distance_kernels()) {
      const cv::Mat mask = epipolar_candidates(low, high, high_from_low, max_angle, k);
      EXPECT_EQ(cv::countNonZero(mask != expected), 0) << to_string(k) << " " << n;
    }
  }
}

// The matches of a subset of the query features (a keyframe's features with a landmark) are the
// all-against-all matches of those features, exactly: for whole-byte SIFT descriptors (the matrix
// product), other floats and binary descriptors (OpenCV's kernels), with duplicates (ties).
TEST(FrontEnd, MutualRatioMatchesOfASubsetAreTheWholeSetsMatchesOfIt) {
  cv::RNG rng(9);
  for (const int kind : {0, 1, 2}) {  // whole-byte floats, floats, bits
    const int norm = kind == 2 ? cv::NORM_HAMMING : cv::NORM_L2;
    cv::Mat base(400, kind == 2 ? 32 : 128, kind == 2 ? CV_8U : CV_32F);
    rng.fill(base, cv::RNG::UNIFORM, 0, kind == 1 ? 1 : 256);
    cv::Mat query = base.rowRange(0, 350).clone(), train = base.rowRange(50, 400).clone();
    if (kind == 2) {
      for (int r = 0; r < train.rows; ++r) train.at<uchar>(r, r % train.cols) ^= 0x5a;
    } else {
      cv::Mat noise(train.size(), CV_32F);
      rng.fill(noise, cv::RNG::NORMAL, 0, kind == 0 ? 20 : 0.1);
      train += noise;
      if (kind == 0) {
        train = cv::min(cv::max(train, 0), 255);
        for (cv::Mat* d : {&query, &train}) {
          for (int r = 0; r < d->rows; ++r) {
            for (int c = 0; c < d->cols; ++c) d->at<float>(r, c) = std::floor(d->at<float>(r, c));
          }
        }
      }
    }
    query.row(3).copyTo(query.row(4));  // a tie: the lower index wins in both
    std::vector<int> subset;
    for (int i = 0; i < query.rows; ++i) {
      if (rng.uniform(0, 5) < 2 || i == 3 || i == 4) subset.push_back(i);
    }
    std::vector<std::pair<int, int>> expected;
    for (const auto& m : mutual_ratio_matches(query, train, norm, 0.8)) {
      if (std::binary_search(subset.begin(), subset.end(), m.first)) expected.push_back(m);
    }
    EXPECT_GT(expected.size(), 50u) << kind;
    EXPECT_EQ(mutual_ratio_matches_of(query, subset, train, norm, 0.8), expected) << kind;
    EXPECT_TRUE(mutual_ratio_matches_of(query, {}, train, norm, 0.8).empty());
  }
}

// The ratio test's verdict (nearest train feature, or -1) is cv::BFMatcher's knnMatch's, k = 2,
// for whole-byte SIFT descriptors, other floats and bits, with ties (the lower index), and on more
// train features than one block of distances (4096), whose nearest two are merged across blocks.
TEST(FrontEnd, RatioTestNearestIsBFMatchersKnnVerdict) {
  cv::RNG rng(11);
  for (const int kind : {0, 1, 2}) {  // whole-byte floats, floats, bits
    const int norm = kind == 2 ? cv::NORM_HAMMING : cv::NORM_L2;
    cv::Mat query(300, kind == 2 ? 32 : 128, kind == 2 ? CV_8U : CV_32F);
    cv::Mat train(9000, query.cols, query.type());
    rng.fill(query, cv::RNG::UNIFORM, 0, kind == 1 ? 1 : 256);
    rng.fill(train, cv::RNG::UNIFORM, 0, kind == 1 ? 1 : 256);
    if (kind == 0) {
      for (cv::Mat* d : {&query, &train}) {
        for (int r = 0; r < d->rows; ++r) {
          for (int c = 0; c < d->cols; ++c) d->at<float>(r, c) = std::floor(d->at<float>(r, c));
        }
      }
    }
    for (int i = 0; i < 60; ++i) query.row(i).copyTo(train.row(97 * i + 40));  // clear nearest
    query.row(0).copyTo(train.row(4100));  // a tie across blocks: the lower index, not passing
    query.row(1).copyTo(train.row(8191));  // ... and within one
    query.row(1).copyTo(train.row(8200));
    std::vector<std::vector<cv::DMatch>> knn;
    cv::BFMatcher(norm).knnMatch(query, train, knn, 2);
    std::vector<int> expected;
    for (const std::vector<cv::DMatch>& m : knn) {
      expected.push_back(m[0].distance < 0.8 * m[1].distance ? m[0].trainIdx : -1);
    }
    EXPECT_GT(std::count_if(expected.begin(), expected.end(), [](int j) { return j >= 0; }), 50)
        << kind;
    EXPECT_EQ(ratio_test_nearest(query, train, norm, 0.8), expected) << kind;
    EXPECT_EQ(ratio_test_nearest(query, train.rowRange(0, 1), norm, 0.8),
              std::vector<int>(query.rows, 0));  // one train feature passes
  }
}

}  // namespace
}  // namespace omni3d
