#include "omni3d/camera_files/calibration_file.h"

#include "omni3d/camera_files/files.h"
#include "omni3d/io/config.h"

namespace omni3d {

UnifiedCamera<double> read_calibration_file(const std::filesystem::path& file) {
  const ConfigNode root = ConfigNode::load(file);
  if (root.has("camera")) return read_unified_camera(root.at("camera"));
  return read_unified_camera(root);
}

}  // namespace omni3d
