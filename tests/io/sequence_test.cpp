// The sequence folder (io/SEQUENCE.md): round trip, a kill between frames, bad data.csv lines,
// unpaired frames, a failed write, and the older render layout.
#include "omni3d/io/sequence.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "child_process.h"
#include "input_error_of.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/frame_source.h"
#include "omni3d/io/image_io.h"
#include "omni3d/io/limits.h"
#include "sequence_frames.h"

namespace omni3d {
namespace {

namespace fs = std::filesystem;
using test_support::frame_image;
using test_support::time_of;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("omni3d_seq_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  return dir;
}

bool same_pixels(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a != b) == 0;
}

void append(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::app);
  out << text;
}

std::string error_of(const fs::path& dir) {
  try {
    read_sequence(dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Sequence, StereoRoundTripGivesTheSameImagesAndTimes) {
  const fs::path dir = fresh_dir("stereo");
  {
    SequenceWriter out(dir, true);
    for (int i = 0; i < 4; ++i) out.add(time_of(i), frame_image(i, 0), frame_image(i, 1));
    EXPECT_EQ(out.size(), 4u);
  }
  write_file_atomic(dir / "stereo_calib.yaml", "x: 1\n");
  write_file_atomic(dir / "rig.yaml", "x: 1\n");  // the old name: the new one wins
  const Sequence seq = read_sequence(dir);
  ASSERT_EQ(seq.frames.size(), 4u);
  EXPECT_EQ(seq.stereo_calib_file, seq.dir / "stereo_calib.yaml");
  EXPECT_TRUE(seq.truth_file.empty());
  for (int i = 0; i < 4; ++i) {
    const SequenceFrame& f = seq.frames[i];
    EXPECT_EQ(f.t_ns, time_of(i));
    EXPECT_TRUE(f.low.is_absolute());
    EXPECT_EQ(f.low, seq.dir / "cam0" / "data" / (std::to_string(time_of(i)) + ".png"));
    EXPECT_TRUE(same_pixels(read_image(f.low), frame_image(i, 0)));
    EXPECT_TRUE(same_pixels(read_image(f.high), frame_image(i, 1)));
  }
  EXPECT_EQ(read_text_file(dir / "cam1" / "data.csv").substr(0, 25), "#timestamp [ns],filename\n");
  fs::remove_all(dir);
}

TEST(Sequence, MonoHasNoHighImages) {
  const fs::path dir = fresh_dir("mono");
  {
    SequenceWriter out(dir, false);
    out.add(5, frame_image(0, 0), {});
    EXPECT_THROW(out.add(6, frame_image(1, 0), frame_image(1, 1)), std::invalid_argument);
    EXPECT_THROW(out.add(5, frame_image(1, 0), {}), std::invalid_argument);  // not increasing
  }
  EXPECT_FALSE(fs::exists(dir / "cam1"));
  const Sequence seq = read_sequence(dir);
  ASSERT_EQ(seq.frames.size(), 1u);
  EXPECT_TRUE(seq.frames[0].high.empty());
  EXPECT_FALSE(seq.stereo);
  // Issue 22 item 3: what needs a stereo pair says so, naming the folder as the user gave it.
  const std::string e =
      testing::input_error_of([&] { require_stereo_sequence(seq, "seq", "SEQ"); });
  EXPECT_EQ(e, "command line: SEQ: a stereo sequence is needed: seq has no cam1");
  fs::remove_all(dir);
}

TEST(Sequence, AStereoSequenceIsStereoEvenWithoutFrames) {
  const fs::path dir = fresh_dir("stereo_empty");
  { SequenceWriter out(dir, true); }
  const Sequence seq = read_sequence(dir);
  EXPECT_TRUE(seq.frames.empty());
  EXPECT_TRUE(seq.stereo);
  EXPECT_NO_THROW(require_stereo_sequence(seq, "seq", "SEQ"));
  fs::remove_all(dir);
}

TEST(Sequence, NeverAppendsToAnExistingSequence) {
  const fs::path dir = fresh_dir("exists");
  { SequenceWriter out(dir, true); }
  EXPECT_THROW(SequenceWriter(dir, true), InputError);
  EXPECT_TRUE(read_sequence(dir).frames.empty());
  fs::remove_all(dir);
}

// sequence_writer_child MODE DIR, forked and exec'd with its output to /dev/null (an orphan must
// not hold ctest's pipe open). The Child is killed and reaped however the test ends.
// The writer child of these tests (sequence_writer_child.cpp) in `mode` on `dir`.
class Child : public omni3d::testing::ChildProcess {
 public:
  Child(const std::string& mode, const fs::path& dir)
      : ChildProcess(OMNI3D_SEQUENCE_WRITER_CHILD, {mode, dir.string()}) {}
};

// Whether the folder lists a pair yet; a folder being written may be half made.
bool lists_a_pair(const fs::path& dir) {
  try {
    return !read_sequence(dir).frames.empty();
  } catch (const std::exception&) {
    return false;
  }
}

// A child writes pairs until it is killed; every pair listed afterwards is complete. The folder is
// read while the child writes (the reader sees the pairs committed so far, not an error).
TEST(Sequence, AKillBetweenOrDuringFramesLeavesEveryListedFrameComplete) {
  using Clock = std::chrono::steady_clock;
  for (int trial = 0; trial < 6; ++trial) {
    const fs::path dir = fresh_dir("kill" + std::to_string(trial));
    Child child("until-killed", dir);
    ASSERT_TRUE(child.started());
    // Once the child has listed a pair (a loaded machine may take a while), a varied delay.
    const Clock::time_point deadline = Clock::now() + std::chrono::seconds(60);
    while (!lists_a_pair(dir) && Clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20 + 37 * trial));
    child.kill();
    const int status = child.wait();
    ASSERT_TRUE(WIFSIGNALED(status))
        << "trial " << trial
        << ": the writer ended by itself (the reader saw no pair while it wrote), status "
        << status;
    const Sequence seq = read_sequence(dir);
    EXPECT_GT(seq.frames.size(), 0u) << "trial " << trial;
    for (size_t i = 0; i < seq.frames.size(); ++i) {
      ASSERT_EQ(seq.frames[i].t_ns, time_of(static_cast<int>(i)));
      ASSERT_TRUE(same_pixels(read_image(seq.frames[i].low), frame_image(static_cast<int>(i), 0)));
      ASSERT_TRUE(same_pixels(read_image(seq.frames[i].high), frame_image(static_cast<int>(i), 1)));
    }
    fs::remove_all(dir);
  }
}

// A full disk (here a file size limit): the pair fails with an error, what was listed stays.
TEST(Sequence, AFailedWriteListsNothingAndKeepsWhatWasWritten) {
  const fs::path dir = fresh_dir("full");
  Child child("disk-full", dir);
  ASSERT_TRUE(child.started());
  const int status = child.wait();
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 7);
  const Sequence seq = read_sequence(dir);
  ASSERT_EQ(seq.frames.size(), 1u);
  EXPECT_TRUE(same_pixels(read_image(seq.frames[0].high), frame_image(0, 1)));
  EXPECT_FALSE(fs::exists(dir / SequenceWriter::image_name(0, time_of(1), ImageBits::k8)));
  fs::remove_all(dir);
}

// Two threads encode a pair's images at once: the same files, byte for byte, as one thread.
TEST(Sequence, TwoThreadsWriteTheSameBytesAsOne) {
  const fs::path one = fresh_dir("one_thread");
  const fs::path two = fresh_dir("two_threads");
  for (const auto& [dir, threads] : {std::pair{one, 1}, std::pair{two, 2}}) {
    SequenceWriter out(dir, true, 1, threads);
    for (int i = 0; i < 3; ++i) {
      out.add(time_of(i), frame_image(i, 0), frame_image(i, 1), ImageBits::k16);
    }
  }
  for (int i = 0; i < 3; ++i) {
    for (int camera = 0; camera < 2; ++camera) {
      const fs::path name = SequenceWriter::image_name(camera, time_of(i), ImageBits::k16);
      EXPECT_EQ(read_text_file(one / name), read_text_file(two / name)) << name;
    }
  }
  for (const char* csv : {"cam0/data.csv", "cam1/data.csv"}) {
    EXPECT_EQ(read_text_file(one / csv), read_text_file(two / csv)) << csv;
  }
  fs::remove_all(one);
  fs::remove_all(two);
}

// A pair whose low image fails while its high one is written beside it: the error is low's, as on
// one thread, and neither image nor a data.csv line of that pair is left.
TEST(Sequence, AFailedImageOnTwoThreadsLeavesNothingOfItsPair) {
  const fs::path dir = fresh_dir("two_threads_fail");
  {
    SequenceWriter out(dir, true, 1, 2);
    out.add(time_of(0), frame_image(0, 0), frame_image(0, 1));
    const std::string e =
        testing::input_error_of([&] { out.add(time_of(1), cv::Mat(), frame_image(1, 1)); });
    EXPECT_NE(e.find(SequenceWriter::image_name(0, time_of(1), ImageBits::k8).string()),
              std::string::npos)
        << e;
    EXPECT_NE(e.find("empty image"), std::string::npos) << e;
    EXPECT_FALSE(fs::exists(dir / SequenceWriter::image_name(1, time_of(1), ImageBits::k8)));
    out.add(time_of(2), frame_image(2, 0), frame_image(2, 1));
  }
  const Sequence seq = read_sequence(dir);
  ASSERT_EQ(seq.frames.size(), 2u);
  EXPECT_EQ(seq.frames[1].t_ns, time_of(2));
  EXPECT_TRUE(same_pixels(read_image(seq.frames[1].high), frame_image(2, 1)));
  fs::remove_all(dir);
}

class BadSequence : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir("bad");
    SequenceWriter out(dir_, true);
    for (int i = 0; i < 2; ++i) out.add(time_of(i), frame_image(i, 0), frame_image(i, 1));
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path csv(int camera) const { return dir_ / ("cam" + std::to_string(camera)) / "data.csv"; }
  fs::path dir_;
};

TEST_F(BadSequence, AMalformedLineIsNamedByFileAndLine) {
  append(csv(0), "12x,foo.png\n");
  const std::string e = error_of(dir_);
  EXPECT_NE(e.find(csv(0).string() + ":4: expected '<timestamp [ns]>,<filename>'"),
            std::string::npos)
      << e;
}

TEST_F(BadSequence, AListedNameThatIsAPathIsRefused) {
  // An image of the other camera, or anywhere else, is not an image of this one.
  append(csv(0), "9,../../cam1/data/" + std::to_string(time_of(0)) + ".png\n");
  const std::string e = error_of(dir_);
  EXPECT_NE(e.find(csv(0).string() + ":4: ../../cam1/data/"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a file name in"), std::string::npos) << e;
}

TEST_F(BadSequence, AListedImageThatIsMissingIsNamed) {
  fs::remove(dir_ / SequenceWriter::image_name(1, time_of(1), ImageBits::k8));
  const std::string e = error_of(dir_);
  EXPECT_NE(e.find(csv(1).string() + ":3: " + std::to_string(time_of(1)) +
                   ".png: listed image is missing"),
            std::string::npos)
      << e;
}

// Issue 22: a frame that is a JPEG cut short is refused when it is read, naming the file.
TEST_F(BadSequence, ATruncatedJpegFrameIsDeliveredAsUnreadable) {
  const fs::path jpeg = dir_ / "full.jpg";
  write_image(jpeg, frame_image(1, 0), ImageBits::k8);
  const std::string whole = read_text_file(jpeg);
  const fs::path frame = dir_ / SequenceWriter::image_name(0, time_of(1), ImageBits::k8);
  write_file_atomic(frame, whole.substr(0, whole.size() / 2));
  SequenceSource source(read_sequence(dir_));
  ASSERT_TRUE(source.next().has_value());
  // Delivered without images and with the reason (the consumer skips it), not with grey rows.
  const std::optional<SourceFrame> cut = source.next();
  ASSERT_TRUE(cut.has_value());
  EXPECT_TRUE(cut->low.empty());
  EXPECT_EQ(cut->unreadable, "unreadable image: " + frame.string() +
                                 ": cannot read image: the JPEG data is cut short (no "
                                 "end-of-image marker)");
}

TEST_F(BadSequence, UnpairedFramesAreErrors) {
  write_file_atomic(dir_ / "cam0" / "data" / "7.png", "");
  append(csv(0), "7,7.png\n");
  EXPECT_NE(error_of(dir_).find(csv(0).string() + ":4: unpaired frame"), std::string::npos)
      << error_of(dir_);
}

TEST_F(BadSequence, OneTrailingHighLineIsAnInterruptedPairButTwoAreAnError) {
  for (int i = 2; i < 4; ++i) {
    write_image(dir_ / SequenceWriter::image_name(1, time_of(i), ImageBits::k8), frame_image(i, 1),
                ImageBits::k8);
  }
  append(csv(1), std::to_string(time_of(2)) + "," + std::to_string(time_of(2)) + ".png\n");
  EXPECT_EQ(read_sequence(dir_).frames.size(), 2u);
  append(csv(1), std::to_string(time_of(3)) + "," + std::to_string(time_of(3)) + ".png\n");
  EXPECT_NE(error_of(dir_).find(csv(1).string() + ":4: unpaired frame"), std::string::npos)
      << error_of(dir_);
}

// Issue 22 item 5: a realtime replay sleeps for the gap between two frames; one longer than
// limits::kMaxFrameGapNs (10^6 s) is refused where it is listed. The limit itself is accepted.
TEST_F(BadSequence, AGapBetweenFramesAboveTheLimitIsNamedByFileAndLine) {
  const std::int64_t last = time_of(1);
  for (const std::int64_t t :
       {last + limits::kMaxFrameGapNs, 2 * limits::kMaxFrameGapNs + last + 1}) {
    for (int camera = 0; camera < 2; ++camera) {
      write_image(dir_ / SequenceWriter::image_name(camera, t, ImageBits::k8),
                  frame_image(2, camera), ImageBits::k8);
      append(csv(camera), std::to_string(t) + "," + std::to_string(t) + ".png\n");
    }
  }
  const std::string e = error_of(dir_);
  EXPECT_NE(e.find(csv(0).string() + ":5: the frame at " +
                   std::to_string(2 * limits::kMaxFrameGapNs + last + 1) + " ns comes 1e+06 s"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("above the limit of 1e+06 s between frames"), std::string::npos) << e;
}

TEST_F(BadSequence, ADuplicateTimeIsNamed) {
  append(csv(0), std::to_string(time_of(0)) + "," + std::to_string(time_of(0)) + ".png\n");
  EXPECT_NE(error_of(dir_).find(csv(0).string() + ":4: timestamp"), std::string::npos)
      << error_of(dir_);
}

TEST(Sequence, AMissingOrForeignFolderIsAnError) {
  EXPECT_NE(error_of("/nonexistent/seq").find("no such sequence folder"), std::string::npos);
  const fs::path dir = fresh_dir("foreign");
  fs::create_directories(dir / "images");
  EXPECT_NE(error_of(dir).find("not a sequence folder"), std::string::npos);
  fs::remove_all(dir);
}

// The older render layout: frames/NNNNNN_<sensor>.png with times in truth.json or the TUM file.
class OldRenderLayout : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir("old");
    for (int i = 0; i < 3; ++i) {
      char name[32];
      for (int camera = 0; camera < 2; ++camera) {
        std::snprintf(name, sizeof(name), "frames/%06d_%s.png", i, camera ? "high" : "low");
        write_image(dir_ / name, frame_image(i, camera), ImageBits::k8);
      }
    }
  }
  void TearDown() override { fs::remove_all(dir_); }
  void check_frames(double seconds_per_frame) const {
    const Sequence seq = read_sequence(dir_);
    ASSERT_EQ(seq.frames.size(), 3u);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(seq.frames[i].t_ns, std::llround(i * seconds_per_frame * 1e9));
      EXPECT_TRUE(same_pixels(read_image(seq.frames[i].low), frame_image(i, 0)));
      EXPECT_TRUE(same_pixels(read_image(seq.frames[i].high), frame_image(i, 1)));
    }
  }
  fs::path dir_;
};

TEST_F(OldRenderLayout, ReadsTimesAndImagesFromTruthJson) {
  std::string frames;
  for (int i = 0; i < 3; ++i) {
    char item[256];
    std::snprintf(item, sizeof(item),
                  "%s{\"time\": %g, \"sensors\": [{\"sensor\": \"low\", \"image\": "
                  "\"frames/%06d_low.png\"}, {\"sensor\": \"high\", \"image\": "
                  "\"frames/%06d_high.png\"}]}",
                  i ? "," : "", i * 0.5, i, i);
    frames += item;
  }
  write_file_atomic(dir_ / "truth.json", "{\"frames\": [" + frames + "]}");
  check_frames(0.5);
  EXPECT_EQ(read_sequence(dir_).truth_file, read_sequence(dir_).dir / "truth.json");
}

TEST_F(OldRenderLayout, ReadsTimesFromTheTrajectoryWithoutTruth) {
  write_file_atomic(dir_ / "trajectory_truth.tum",
                    "0 0 0 0 0 0 0 1\n0.25 0 0 0 0 0 0 1\n0.5 0 0 0 0 0 0 1\n");
  check_frames(0.25);
}

TEST_F(OldRenderLayout, WithoutTimesOrWithAMissingImageIsAnError) {
  EXPECT_NE(error_of(dir_).find("needs truth.json or trajectory_truth.tum"), std::string::npos);
  write_file_atomic(dir_ / "trajectory_truth.tum",
                    "0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n"
                    "2 0 0 0 0 0 0 1\n3 0 0 0 0 0 0 1\n");
  EXPECT_NE(error_of(dir_).find("trajectory_truth.tum:4: frames/000003_low.png: listed image is "
                                "missing"),
            std::string::npos)
      << error_of(dir_);
}

TEST_F(OldRenderLayout, AGapBetweenFramesAboveTheLimitIsRefused) {
  write_file_atomic(dir_ / "trajectory_truth.tum",
                    "0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n9e9 0 0 0 0 0 0 1\n");
  EXPECT_NE(
      error_of(dir_).find("000002_low.png: the frame at 9000000000000000000 ns comes 9e+09 s"),
      std::string::npos)
      << error_of(dir_);
}

}  // namespace
}  // namespace omni3d
