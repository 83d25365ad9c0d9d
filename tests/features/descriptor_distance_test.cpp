// The whole-byte distance kernels: every kernel this CPU runs gives the portable product's
// distances, and cv::batchDistance's, bit for bit, on sizes that end inside a block of rows or of
// train descriptors, on fewer than 128 columns and on views of larger matrices; the check of
// whole-byte descriptors (by each kernel) rejects anything else.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "omni3d/features/descriptor_distance.h"

namespace omni3d {
namespace {

cv::Mat whole_bytes(int rows, int cols, cv::RNG& rng) {
  cv::Mat d(rows, cols, CV_32F);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) d.at<float>(r, c) = static_cast<float>(rng.uniform(0, 256));
  }
  return d;
}

// The same bits in every element (a NaN or an off-by-one column would differ).
bool same_bits(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return false;
  for (int r = 0; r < a.rows; ++r) {
    if (std::memcmp(a.ptr(r), b.ptr(r), a.cols * a.elemSize()) != 0) return false;
  }
  return true;
}

cv::Mat opencv_distances(const cv::Mat& query, const cv::Mat& train) {
  cv::Mat all;
  cv::batchDistance(query, train, all, CV_32F, cv::noArray(), cv::NORM_L2);
  return all;
}

TEST(DescriptorDistance, ThePortableKernelIsAlwaysAvailableAndFirst) {
  const std::vector<DistanceKernel> kernels = available_distance_kernels();
  ASSERT_FALSE(kernels.empty());
  EXPECT_EQ(kernels.front(), DistanceKernel::kPortable);
  EXPECT_EQ(best_distance_kernel(), kernels.back());
  for (const DistanceKernel k : kernels) std::printf("kernel %s\n", to_string(k).c_str());
}

TEST(DescriptorDistance, EveryKernelGivesThePortableAndOpenCVBitsOnAwkwardSizes) {
  cv::RNG rng(11);
  const int sizes[] = {1, 15, 16, 17, 33, 1000};
  for (const int cols : {128, 127, 64, 1}) {
    for (const int query_rows : sizes) {
      for (const int train_rows : sizes) {
        const cv::Mat query = whole_bytes(query_rows, cols, rng);
        const cv::Mat train = whole_bytes(train_rows, cols, rng);
        const cv::Mat portable = whole_byte_distances(query, train, DistanceKernel::kPortable);
        ASSERT_TRUE(same_bits(portable, opencv_distances(query, train)))
            << query_rows << " x " << train_rows << " x " << cols;
        for (const DistanceKernel k : available_distance_kernels()) {
          EXPECT_TRUE(same_bits(whole_byte_distances(query, train, k), portable))
              << to_string(k) << ": " << query_rows << " x " << train_rows << " x " << cols;
        }
      }
    }
  }
}

// The extremes (every value 0 or 255: the largest sums) and identical rows (distance 0), in views
// whose rows are further apart than their length.
TEST(DescriptorDistance, EveryKernelGivesThePortableBitsOnExtremesAndViews) {
  cv::RNG rng(12);
  cv::Mat big_query(70, 140, CV_32F), big_train(300, 140, CV_32F);
  for (cv::Mat* m : {&big_query, &big_train}) {
    for (int r = 0; r < m->rows; ++r) {
      for (int c = 0; c < m->cols; ++c) m->at<float>(r, c) = rng.uniform(0, 2) ? 255.0f : 0.0f;
    }
  }
  big_query.row(5).copyTo(big_train.row(200));
  const cv::Mat query = big_query(cv::Rect(3, 1, 128, 67));
  const cv::Mat train = big_train(cv::Rect(3, 0, 128, 289));
  ASSERT_TRUE(whole_byte_descriptors(query) && whole_byte_descriptors(train));
  const cv::Mat portable = whole_byte_distances(query, train, DistanceKernel::kPortable);
  EXPECT_EQ(portable.at<float>(4, 200), 0.0f);
  EXPECT_TRUE(same_bits(portable, opencv_distances(query, train)));
  for (const DistanceKernel k : available_distance_kernels()) {
    EXPECT_TRUE(same_bits(whole_byte_distances(query, train, k), portable)) << to_string(k);
  }
}

TEST(DescriptorDistance, AKernelThisCPULacksIsAnErrorNotACrash) {
  cv::RNG rng(15);
  const cv::Mat some = whole_bytes(5, 128, rng);
  const auto unknown = static_cast<DistanceKernel>(99);
  EXPECT_THROW(check_distance_kernel(unknown, "test"), std::invalid_argument);
  EXPECT_THROW(whole_byte_distances(some, some, unknown), std::invalid_argument);
  EXPECT_THROW(whole_byte_descriptors(some, unknown), std::invalid_argument);
  for (const DistanceKernel k : available_distance_kernels()) {
    EXPECT_NO_THROW(check_distance_kernel(k, "test")) << to_string(k);
  }
}

TEST(DescriptorDistance, EmptySetsGiveAnEmptyMatrixOfTheirShape) {
  cv::RNG rng(13);
  const cv::Mat some = whole_bytes(5, 128, rng), none(0, 128, CV_32F);
  for (const DistanceKernel k : available_distance_kernels()) {
    EXPECT_EQ(whole_byte_distances(none, some, k).size(), cv::Size(5, 0)) << to_string(k);
    EXPECT_EQ(whole_byte_distances(some, none, k).size(), cv::Size(0, 5)) << to_string(k);
  }
}

// Every kernel's check, with the bad value at each place of a row (so in every lane and past the
// last whole register).
TEST(DescriptorDistance, OnlyWholeBytesInFloatsOfAtMost128ColumnsAreWholeByteDescriptors) {
  cv::RNG rng(14);
  for (const DistanceKernel k : available_distance_kernels()) {
    for (const int cols : {128, 61, 1}) {
      cv::Mat d = whole_bytes(3, cols, rng);
      d.at<float>(0, 0) = -0.0f;
      d.at<float>(1, cols - 1) = 255.0f;
      EXPECT_TRUE(whole_byte_descriptors(d, k)) << to_string(k);
      for (const float bad :
           {0.5f, 254.5f, 256.0f, -1.0f, 1e9f, -1e9f, std::numeric_limits<float>::quiet_NaN(),
            std::numeric_limits<float>::infinity()}) {
        for (int c = 0; c < cols; ++c) {
          cv::Mat e = d.clone();
          e.at<float>(2, c) = bad;
          EXPECT_FALSE(whole_byte_descriptors(e, k)) << to_string(k) << " " << bad << " at " << c;
        }
      }
    }
    EXPECT_FALSE(whole_byte_descriptors(whole_bytes(2, 129, rng), k));
    cv::Mat bytes;
    whole_bytes(2, 128, rng).convertTo(bytes, CV_8U);
    EXPECT_FALSE(whole_byte_descriptors(bytes, k));
  }
}

}  // namespace
}  // namespace omni3d
