// The writer that sequence_test.cpp kills or starves, as a program of its own: the test forks and
// execs it, so the child inherits none of the test process's threads or locks (a fork of a
// threaded process may deadlock in its first malloc or OpenImageIO call).
//
//   sequence_writer_child until-killed DIR   writes pairs 0, 1, ... (exits 0 after kMaxPairs)
//   sequence_writer_child disk-full DIR      writes pair 0, then pair 1 under a 200-byte file limit
//
// Exit codes: 7 the starved pair failed with an InputError (expected), 0 it did not fail (or all
// kMaxPairs were written: the test did not kill in time),
// 2 bad arguments, 3 any other error. An alarm ends a child that nobody kills.
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdlib>
#include <exception>
#include <string>

#include "omni3d/io/error.h"
#include "omni3d/io/sequence.h"
#include "sequence_frames.h"

namespace {

using omni3d::test_support::frame_image;
using omni3d::test_support::time_of;

// Enough pairs for the kill to land while writing (the test kills 20-205 ms after it reads the
// first listed pair; about 2,400 pairs/s here), few enough to read back in seconds.
constexpr int kMaxPairs = 20000;

[[noreturn]] void write_until_killed(const std::string& dir) {
  omni3d::SequenceWriter out(dir, true);
  for (int i = 0; i < kMaxPairs; ++i) out.add(time_of(i), frame_image(i, 0), frame_image(i, 1));
  std::_Exit(0);
}

[[noreturn]] void write_until_disk_full(const std::string& dir) {
  ::signal(SIGXFSZ, SIG_IGN);
  omni3d::SequenceWriter out(dir, true);
  out.add(time_of(0), frame_image(0, 0), frame_image(0, 1));
  const rlimit limit{200, 200};  // bytes: too small for a PNG of noise
  ::setrlimit(RLIMIT_FSIZE, &limit);
  cv::Mat noise(400, 400, CV_8U);
  cv::randu(noise, 0, 255);
  try {
    out.add(time_of(1), noise, noise);
  } catch (const omni3d::InputError&) {
    std::_Exit(7);
  }
  std::_Exit(0);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) return 2;
  ::alarm(300);  // SIGALRM ends the child if the test that started it is gone
  const std::string mode = argv[1];
  try {
    if (mode == "until-killed") write_until_killed(argv[2]);
    if (mode == "disk-full") write_until_disk_full(argv[2]);
  } catch (const std::exception&) {
    return 3;
  }
  return 2;
}
