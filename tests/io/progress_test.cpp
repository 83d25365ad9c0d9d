// The progress line's text, its redraws (in place, rate-limited, the last step always) and its
// silence when it is off, on a file and a clock of the test's own.
#include "omni3d/io/progress.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace omni3d {
namespace {

TEST(ProgressText, DoneTotalRateAndTimeLeft) {
  EXPECT_EQ(progress_text("render", 12, 40, "images", 4.0, "(low)"),
            "render: 12/40 images  3.00/s  0:09 left  (low)");
  EXPECT_EQ(progress_text("calibrate", 40, 40, "images", 20.0, ""),
            "calibrate: 40/40 images  2.00/s  0:00 left");
  EXPECT_EQ(progress_text("slam", 250, 0, "frames", 10.0, "tracking"),
            "slam: 250 frames  25.0/s  tracking");  // a live source: no total, no time left
  EXPECT_EQ(progress_text("render", 0, 40, "images", 0.0, ""),
            "render: 0/40 images  --/s  --:-- left");
}

TEST(ProgressText, Durations) {
  EXPECT_EQ(duration_text(9.4), "0:09");
  EXPECT_EQ(duration_text(725), "12:05");
  EXPECT_EQ(duration_text(3723), "1:02:03");
  EXPECT_EQ(duration_text(NAN), "--:--");
  EXPECT_EQ(duration_text(-1), "--:--");
  EXPECT_EQ(duration_text(INFINITY), "--:--");
}

class ProgressLineTest : public ::testing::Test {
 protected:
  void SetUp() override { file_ = std::tmpfile(); }
  void TearDown() override { std::fclose(file_); }
  std::string written() {
    std::fflush(file_);
    std::rewind(file_);
    std::string s;
    for (int c; (c = std::fgetc(file_)) != EOF;) s += static_cast<char>(c);
    return s;
  }
  std::FILE* file_ = nullptr;
  double now_ = 100.0;
};

TEST_F(ProgressLineTest, RewritesInPlaceAtMostFourTimesASecondAndAlwaysTheLastStep) {
  {
    ProgressLine p("render", 4, "images", file_, [this] { return now_; });
    EXPECT_TRUE(p.shown());
    now_ += 1.0;
    p.step();  // drawn: the first
    now_ += 0.1;
    p.step();  // within 0.25 s of the last: not drawn
    now_ += 0.5;
    p.step();
    now_ += 0.01;
    p.step("done");  // the last: drawn however soon
  }
  EXPECT_EQ(written(),
            "\rrender: 1/4 images  1.00/s  0:03 left\033[K"
            "\rrender: 3/4 images  1.88/s  0:01 left\033[K"
            "\rrender: 4/4 images  2.48/s  0:00 left  done\033[K"
            "\n");
}

TEST_F(ProgressLineTest, NotesGoAboveTheLineWhichIsRedrawn) {
  ProgressLine p("slam", 0, "frames", file_, [this] { return now_; });
  now_ += 2.0;
  p.step("tracking");
  p.note("slam: frame 1 lost: too few matches");
  p.finish();
  p.finish();  // once
  EXPECT_EQ(written(),
            "\rslam: 1 frames  0.50/s  tracking\033[K"
            "\r\033[Kslam: frame 1 lost: too few matches\n"
            "\rslam: 1 frames  0.50/s  tracking\033[K"
            "\n");
}

TEST(ProgressLine, OffOrNotATerminalWritesNothing) {
  // ctest's stderr is a pipe or a file, never a terminal: the line stays off even when enabled.
  if (::isatty(2)) GTEST_SKIP() << "stderr is a terminal";
  ProgressLine on("render", 3, "images", true), off("render", 3, "images", false);
  EXPECT_FALSE(on.shown());
  EXPECT_FALSE(off.shown());
}

}  // namespace
}  // namespace omni3d
