#pragma once
// A sequence folder (DESIGN.md "Files"), the one reader every estimator command uses.
//
//   Sequence seq = read_sequence("out/facade/render");
//   for (const SequenceFrame& f : seq.frames) { read_image(f.low); read_image(f.high); }
//
// Interim reader (slam branch): the older render layout only (frames/NNNNNN_low.png and
// NNNNNN_high.png, times from trajectory_truth.tum or odometry.tum, else 1 s apart). The capture
// work replaces it with the EuRoC reader of the same signature.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace omni3d {

struct SequenceFrame {
  std::int64_t t_ns = 0;       // time stamp of the pair (the low image's)
  std::filesystem::path low;   // absolute path of the cam0 image
  std::filesystem::path high;  // absolute path of the cam1 image; empty for a mono sequence
};

struct Sequence {
  std::filesystem::path dir;
  std::vector<SequenceFrame> frames;  // sorted by t_ns, paired low/high
  // Files beside the images; empty path when absent.
  std::filesystem::path rig_file, truth_file, trajectory_truth_file, odometry_file, capture_file;
};

// InputError naming the file and line on bad input (missing folder, no frames, unpaired frames).
Sequence read_sequence(const std::filesystem::path& dir);

}  // namespace omni3d
