#include "fuzz_targets.h"

#include <unistd.h>

#include <array>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>

#include "omni3d/camera_files/calibration_file.h"
#include "omni3d/camera_files/files.h"
#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"
#include "omni3d/io/sequence.h"
#include "omni3d/pipelines/calib_files.h"
#include "omni3d/pipelines/odometry_file.h"
#include "omni3d/pipelines/stereo_calib_file.h"
#include "omni3d/pipelines/trajectory_files.h"
#include "omni3d/runner/baseline.h"
#include "omni3d/runner/run.h"
#include "omni3d/runner/scenario.h"
#include "omni3d/sim/scene_io.h"
#include "omni3d/slam/sequence_slam.h"

namespace omni3d::fuzz {
namespace fs = std::filesystem;

namespace {

// The sequence index (io/SEQUENCE.md), as read_sequence reads it: the input is cam0/data.csv
// and, after its first form feed, cam1/data.csv (none without one), of a folder whose cam0/data
// and cam1/data hold the images 0.png to 9.png (empty files: the index is checked, not the
// pixels).
void load_sequence_index(const fs::path& file) {
  const fs::path dir = file.parent_path() / "sequence";
  for (const char* camera : {"cam0", "cam1"}) {
    fs::create_directories(dir / camera / "data");
    for (int i = 0; i < 10; ++i) {
      const fs::path image = dir / camera / "data" / (std::to_string(i) + ".png");
      if (!fs::exists(image)) std::ofstream{image};
    }
  }
  std::ifstream in(file, std::ios::binary);
  const std::string input{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const size_t split = input.find('\f');
  std::ofstream(dir / "cam0" / "data.csv", std::ios::binary | std::ios::trunc)
      << input.substr(0, split);
  std::error_code ignored;
  fs::remove(dir / "cam1" / "data.csv", ignored);
  if (split != std::string::npos) {
    std::ofstream(dir / "cam1" / "data.csv", std::ios::binary) << input.substr(split + 1);
  }
  read_sequence(dir);
}

// Every loader a user's file reaches, with the file name its command would typically see.
const std::array kTargets = {
    Target{"scenario", "scenario.yaml", [](const fs::path& f) { load_scenario(f); }},
    Target{"scene", "scene.yaml", [](const fs::path& f) { sim::load_scene(f); }},
    Target{"design", "design.yaml", [](const fs::path& f) { sim::load_design(f); }},
    Target{"trajectory", "trajectory.yaml", [](const fs::path& f) { sim::load_trajectory(f); }},
    Target{"calibration", "CALIB.yaml", [](const fs::path& f) { read_calibration_file(f); }},
    Target{"opencv_omnidir", "omnidir.yaml", [](const fs::path& f) { read_omnidir_file(f); }},
    Target{"kalibr", "camchain.yaml", [](const fs::path& f) { read_kalibr_file(f); }},
    Target{"corners", "corners.yaml", [](const fs::path& f) { pipelines::read_corners_file(f); }},
    Target{"stereo_calib", "stereo_calib.yaml",
           [](const fs::path& f) { pipelines::read_stereo_calib(f); }},
    // The extension does not restrict the format: OpenImageIO tries every reader it has when
    // the one of the extension refuses the file (the seeds hold PNG, EXR, JPEG and TIFF).
    Target{"image", "image.png", [](const fs::path& f) { read_image_gray_float(f); }},
    Target{"sequence_index", "data.csv", load_sequence_index},
    // TUM, EuRoC CSV and KITTI poses, the format detected from the content (omni3d eval).
    Target{"trajectory_file", "trajectory.txt",
           [](const fs::path& f) { pipelines::read_trajectory_file(f); }},
    // A sequence's wheel odometry: TUM poses after `# KEY: VALUE` noise and body_from_low lines.
    Target{"odometry", "odometry.tum", [](const fs::path& f) { pipelines::read_odometry(f); }},
    // `run --check --baseline DIR`: DIR/<scenario>.json.
    Target{"baseline", "demo.json",
           [](const fs::path& f) { load_baseline(f.parent_path(), "demo"); }},
    // A variant cache entry's result.json (its files listed relative to the entry's output/).
    Target{"variant_result", "result.json",
           [](const fs::path& f) { load_stage_result(f, f.parent_path() / "output"); }},
};

// This process's folder for inputs, removed at exit.
class InputFolder {
 public:
  InputFolder() : path_(fs::temp_directory_path() / ("omni3d-fuzz-" + std::to_string(::getpid()))) {
    fs::create_directories(path_);
  }
  ~InputFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

}  // namespace

const Target* find_target(std::string_view name) {
  for (const Target& target : kTargets) {
    if (name == target.name) return &target;
  }
  return nullptr;
}

std::vector<std::string> target_names() {
  std::vector<std::string> names;
  for (const Target& target : kTargets) names.emplace_back(target.name);
  return names;
}

void run_target(const Target& target, const std::uint8_t* data, std::size_t size) {
  static const InputFolder folder;
  const fs::path file = folder.path() / target.file_name;
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    target.load(file);
  } catch (const InputError&) {
    // The loader refused the input with a message: what it should do.
  }
}

}  // namespace omni3d::fuzz
