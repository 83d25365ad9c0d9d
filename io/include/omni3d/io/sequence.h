#pragma once
// One sequence format for renders and captures (io/SEQUENCE.md): EuRoC's ASL layout,
// cam0/data/<t_ns>.png + cam0/data.csv for the LOW sensor, cam1/... for the HIGH one, and our
// files beside them (stereo_calib.yaml, truth.json, trajectory_truth.tum, odometry.tum,
// capture.json).
//
//   SequenceWriter out("seq", /*stereo=*/true);          // cam0/, cam1/ and their data.csv
//   out.add(t_ns, low_image, high_image);                 // images renamed in, then listed
//   const Sequence seq = read_sequence("seq");            // InputError naming file:line
//   for (const SequenceFrame& f : seq.frames) use(read_image(f.low), read_image(f.high));
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "omni3d/io/image_io.h"

namespace omni3d {

struct SequenceFrame {
  std::int64_t t_ns = 0;       // time stamp of the pair (the low image's)
  std::filesystem::path low;   // absolute path of the cam0 image
  std::filesystem::path high;  // absolute path of the cam1 image; empty for a mono sequence
};

struct Sequence {
  std::filesystem::path dir;
  std::vector<SequenceFrame> frames;  // sorted by t_ns, paired low/high
  bool stereo = false;                // cam1 is there (the high images), even with no frame
  // Files beside the images; empty path when absent. stereo_calib.yaml (a render's sensors as a
  // stereo calibration, pipelines/stereo_calib_file.h), else rig.yaml, its name before issue 28.
  std::filesystem::path stereo_calib_file, truth_file, trajectory_truth_file, odometry_file,
      capture_file;
};

// The images of camera 0 (low, cam0) or 1 (high, cam1) in time order; empty high paths of a mono
// sequence are left out.
std::vector<std::filesystem::path> sequence_images(const Sequence& sequence, int camera);

// An InputError "a stereo sequence is needed: GIVEN has no cam1" (naming `flag`) unless
// `sequence` is stereo; `given` is the folder as the user named it.
void require_stereo_sequence(const Sequence& sequence, const std::string& given,
                             const std::string& flag);

// A time in seconds (trajectories, truth.json) as the sequence's integer nanoseconds.
std::int64_t sequence_time_ns(double seconds);

// Reads a sequence folder: the EuRoC layout, or the older render layout (frames/NNNNNN_low.png ...,
// times from truth.json / trajectory_truth.tum). InputError naming the file and line on bad input
// (missing folder, malformed data.csv, a listed image that is missing, unpaired frames, two
// consecutive frames further apart than limits::kMaxFrameGapNs).
Sequence read_sequence(const std::filesystem::path& dir);

// Writes a sequence folder frame pair by frame pair. Each pair is committed in this order: both
// images written under a temporary name and renamed, cam1/data.csv's line appended, then
// cam0/data.csv's line appended (one write each, flushed). cam0/data.csv is thus the commit log:
// a kill at any moment leaves every pair it lists complete, and at most one trailing cam1 line
// without its cam0 line, which read_sequence ignores.
class SequenceWriter {
 public:
  // Creates dir/cam0/data (and dir/cam1/data when `stereo`) with data.csv headers. A folder that
  // already holds a cam0/data.csv is an InputError: a sequence is never appended to by accident.
  // png_compression: write_image's zlib level (-1: the default; 1 keeps up with live capture).
  // threads: 2 encodes a pair's two images at once (the bytes do not depend on it).
  SequenceWriter(std::filesystem::path dir, bool stereo, int png_compression = -1, int threads = 1);
  ~SequenceWriter();
  SequenceWriter(const SequenceWriter&) = delete;
  SequenceWriter& operator=(const SequenceWriter&) = delete;

  // Adds the pair at t_ns (> the previous pair's). `high` must be empty exactly when the sequence
  // is mono. PNG for 8/16 bits, EXR for float. InputError naming the file on a failed write
  // (full disk): the pair is then not listed and what was listed before stays intact.
  SequenceFrame add(std::int64_t t_ns, const cv::Mat& low, const cv::Mat& high,
                    ImageBits bits = ImageBits::k8);

  // The image of camera 0 (low) or 1 (high) at t_ns, relative to dir (e.g. "cam0/data/5.png").
  static std::filesystem::path image_name(int camera, std::int64_t t_ns, ImageBits bits);

  // The folder has been renamed to `dir` (a StagingDir committed while the writing goes on):
  // later pairs go there. The data.csv files stay open across the rename.
  void relocate(std::filesystem::path dir);

  const std::filesystem::path& dir() const { return dir_; }
  bool stereo() const { return stereo_; }
  std::size_t size() const { return count_; }

 private:
  void append_line(int camera, std::int64_t t_ns, ImageBits bits);

  std::filesystem::path dir_;
  bool stereo_;
  int png_compression_;
  int threads_;
  int csv_fd_[2] = {-1, -1};
  std::int64_t last_t_ns_ = 0;
  std::size_t count_ = 0;
};

}  // namespace omni3d
