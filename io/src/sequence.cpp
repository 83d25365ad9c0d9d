#include "omni3d/io/sequence.h"

#include <cmath>
#include <map>
#include <regex>
#include <sstream>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"

namespace omni3d {
namespace fs = std::filesystem;

namespace {

fs::path if_exists(const fs::path& p) { return fs::exists(p) ? p : fs::path(); }

// The first number of each non-comment line of a TUM file: the frame times, in seconds.
std::vector<double> tum_times(const fs::path& file) {
  std::vector<double> times;
  std::istringstream lines(read_text_file(file));
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    double t = 0;
    if (!(fields >> t) || !std::isfinite(t)) {
      throw InputError(file.string(), number, "t", "expected a time stamp");
    }
    times.push_back(t);
  }
  return times;
}

}  // namespace

Sequence read_sequence(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir.string(), 0, "", "not a sequence folder");
  Sequence seq;
  seq.dir = fs::absolute(dir);
  seq.rig_file = if_exists(seq.dir / "rig.yaml");
  seq.truth_file = if_exists(seq.dir / "truth.json");
  seq.trajectory_truth_file = if_exists(seq.dir / "trajectory_truth.tum");
  seq.odometry_file = if_exists(seq.dir / "odometry.tum");
  seq.capture_file = if_exists(seq.dir / "capture.json");
  const fs::path frames = seq.dir / "frames";
  if (!fs::is_directory(frames)) {
    throw InputError(frames.string(), 0, "", "no frames/ folder (render layout expected)");
  }
  static const std::regex kName(R"((\d{6})_(low|high)\.(png|exr|tif|tiff))");
  std::map<int, SequenceFrame> by_index;
  for (const fs::directory_entry& e : fs::directory_iterator(frames)) {
    std::smatch m;
    const std::string name = e.path().filename().string();
    if (!std::regex_match(name, m, kName)) continue;
    SequenceFrame& f = by_index[std::stoi(m[1].str())];
    (m[2].str() == "low" ? f.low : f.high) = e.path();
  }
  if (by_index.empty()) throw InputError(frames.string(), 0, "", "no NNNNNN_low.png frames");
  std::vector<double> times;
  if (!seq.trajectory_truth_file.empty()) {
    times = tum_times(seq.trajectory_truth_file);
  } else if (!seq.odometry_file.empty()) {
    times = tum_times(seq.odometry_file);
  }
  for (auto& [index, frame] : by_index) {
    if (frame.low.empty()) {
      throw InputError(frame.high.string(), 0, "", "frame has no matching _low image");
    }
    const double t = index < static_cast<int>(times.size()) ? times[index] : index;
    frame.t_ns = std::llround(t * 1e9);
    seq.frames.push_back(frame);
  }
  return seq;
}

}  // namespace omni3d
