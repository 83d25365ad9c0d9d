// The writer's queue overflowing: pairs pushed faster than they can be written are refused and
// counted (the capture loop's pairs_lost_to_writer), and what is on disk is exactly the pairs that
// were accepted, each complete, in order.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <random>
#include <string>

#include <opencv2/core.hpp>

#include "omni3d/capture/stereo_capture.h"
#include "omni3d/io/image_io.h"
#include "omni3d/io/sequence.h"

namespace omni3d::capture {
namespace {
namespace fs = std::filesystem;

// Noise compresses badly: each pair takes the writer milliseconds, a push microseconds.
cv::Mat noise_image(std::mt19937& rng) {
  cv::Mat image(480, 640, CV_8UC1);
  std::uniform_int_distribution<int> value(0, 255);
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c) image.at<uint8_t>(r, c) = static_cast<uint8_t>(value(rng));
  }
  return image;
}

TEST(PairWriter, AFullQueueRefusesPairsAndTheSequenceHoldsExactlyTheAcceptedOnes) {
  const fs::path out =
      fs::temp_directory_path() / ("omni3d_pair_writer_" + std::to_string(getpid()));
  fs::remove_all(out);
  std::mt19937 rng(3);
  const cv::Mat images[2] = {noise_image(rng), noise_image(rng)};
  constexpr int kPushed = 200;
  std::map<std::int64_t, int> accepted;  // t_ns -> which image the low frame holds
  int refused = 0;
  {
    PairWriter writer(out, 1, /*capacity=*/2);
    for (int k = 0; k < kPushed; ++k) {
      FramePair pair;
      pair.low.t_ns = 1'000'000'000 + 33'000'000LL * k;
      pair.high.t_ns = pair.low.t_ns + 1'000'000;
      pair.low.image = images[k % 2].clone();
      pair.high.image = images[(k + 1) % 2].clone();
      if (writer.push(std::move(pair))) {
        accepted[1'000'000'000 + 33'000'000LL * k] = k % 2;
      } else {
        ++refused;
      }
    }
    writer.close();
    EXPECT_EQ(writer.error(), "");
    EXPECT_EQ(writer.written(), static_cast<int>(accepted.size()));
    EXPECT_EQ(writer.folder(), out);
  }
  // 200 pushes in a loop against a queue of 2 and a writer that compresses 640x480 noise twice a
  // pair: the queue overflows.
  EXPECT_GT(refused, 0);
  EXPECT_EQ(refused + static_cast<int>(accepted.size()), kPushed);
  const Sequence sequence = read_sequence(out);
  ASSERT_EQ(sequence.frames.size(), accepted.size());
  const std::vector<fs::path> low = sequence_images(sequence, 0);
  const std::vector<fs::path> high = sequence_images(sequence, 1);
  size_t i = 0;
  for (const auto& [t_ns, which] : accepted) {
    EXPECT_EQ(sequence.frames[i].t_ns, t_ns);
    EXPECT_EQ(cv::norm(read_image(low[i]), images[which], cv::NORM_INF), 0.0) << i;
    EXPECT_EQ(cv::norm(read_image(high[i]), images[1 - which], cv::NORM_INF), 0.0) << i;
    ++i;
  }
  fs::remove_all(out);
}

}  // namespace
}  // namespace omni3d::capture
