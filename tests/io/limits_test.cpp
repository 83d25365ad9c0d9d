// The stated limits (io/limits.h): input files are regular and bounded; image headers, thread
// counts and other sizes beyond their limit are refused with the value and the limit named.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "input_error_of.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/config.h"
#include "omni3d/io/image_io.h"
#include "omni3d/io/limits.h"

namespace omni3d {
namespace {
namespace fs = std::filesystem;

using omni3d::testing::scratch_dir;

template <typename F>
std::string error_of(F&& f) {
  return omni3d::testing::input_error_of(f);
}

TEST(InputFiles, DeviceFifoAndFolderAreRefusedByEveryReader) {
  const fs::path dir = scratch_dir("special");
  const fs::path fifo = dir / "pipe.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const fs::path& file : {fs::path("/dev/zero"), fifo}) {
    // Each would hang or read forever if opened: refused from its status alone.
    const std::string expected = file.string() + ": is not a regular file (a device or a FIFO?)";
    EXPECT_EQ(error_of([&] { ConfigNode::load(file); }), expected);
    EXPECT_EQ(error_of([&] { read_image(file); }), expected);
    EXPECT_EQ(error_of([&] { read_text_file(file); }), expected);
  }
  EXPECT_EQ(error_of([&] { ConfigNode::load(dir); }), dir.string() + ": is a folder, not a file");
  EXPECT_EQ(error_of([&] { read_image(dir); }), dir.string() + ": is a folder, not a file");
  EXPECT_EQ(error_of([&] { check_input_file(dir, 10); }),
            dir.string() + ": is a folder, not a file");
  fs::remove_all(dir);
}

TEST(InputFiles, AFileAboveTheSizeLimitIsRefused) {
  const fs::path dir = scratch_dir("size");
  write_file_atomic(dir / "a.yaml", "a: 12345\n");
  EXPECT_EQ(error_of([&] { check_input_file(dir / "a.yaml", 8); }),
            (dir / "a.yaml").string() + ": is 9 bytes, above the limit of 8");
  EXPECT_EQ(error_of([&] { check_input_file(dir / "a.yaml", 9); }), "");
  fs::remove_all(dir);
}

TEST(InputFiles, MissingFileSaysSo) {
  EXPECT_EQ(error_of([] { read_text_file("/nonexistent/a.json"); }),
            "/nonexistent/a.json: cannot open file");
}

// A PGM header claiming 100000 x 100000 pixels, followed by a few bytes of them.
TEST(ImageLimits, HugeHeaderIsRefusedBeforeThePixelsAreAllocated) {
  const fs::path dir = scratch_dir("header");
  const fs::path file = dir / "huge.pgm";
  write_file_atomic(file, "P5\n100000 100000\n255\n" + std::string(64, '\x80'));
  EXPECT_EQ(error_of([&] { read_image(file); }),
            file.string() + ": image size (side): 100000 is above the limit of 16384");
  write_file_atomic(file, "P5\n4 2\n255\n" + std::string(8, '\x80'));  // the same, in bounds
  EXPECT_EQ(read_image(file).size(), cv::Size(4, 2));
  fs::remove_all(dir);
}

TEST(ImageLimits, PixelCountIsLimitedToo) {
  EXPECT_EQ(error_of([] { check_image_size(16384, 16384, "x.png", 0, "image size"); }),
            "x.png: image size (pixels): 268435456 is above the limit of 67108864");
  EXPECT_EQ(error_of([] { check_image_size(8192, 8192, "x.png", 0, "image size"); }), "");
  EXPECT_EQ(error_of([] { check_image_size(0, 10, "x.png", 3, "camera"); }),
            "x.png:3: camera: image size 0x10 is empty");
}

TEST(ThreadLimits, AboveTheLimitOrNegativeIsRefused) {
  EXPECT_EQ(error_of([] { resolved_thread_count(40000); }),
            "command line: --threads: 40000 is above the limit of 256");
  EXPECT_EQ(error_of([] { resolved_thread_count(1000000000); }),
            "command line: --threads: 1000000000 is above the limit of 256");
  EXPECT_NE(error_of([] { resolved_thread_count(-1); }), "");
  EXPECT_EQ(resolved_thread_count(3), 3);
  EXPECT_EQ(resolved_thread_count(limits::kMaxThreads), limits::kMaxThreads);
  const int all = resolved_thread_count(0);
  EXPECT_GE(all, 1);
  EXPECT_LE(all, limits::kMaxThreads);
}

}  // namespace
}  // namespace omni3d
