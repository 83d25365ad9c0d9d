#pragma once
// Ground truth of a rendered sequence, in memory and as truth.json (schema in sim/README.md).
// Only scoring code reads it; the estimator never does.
//
//   SequenceTruth truth = render_sequence(scene, rig, trajectory, options, "out/seq");
//   const CornerTruth& c = truth.frames[0].sensors[0].boards[0].corners[17];
//   if (c.visible) use(c.pixel);
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "omni3d/model/rigid3.h"
#include "omni3d/model/unified_camera.h"
#include "omni3d/sim/design.h"

namespace omni3d::sim {

struct CornerTruth {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // exact, through the real mirror
  // The exact map has a solution: a reflection point on the mirror inside the rim (pixel is
  // meaningful only then).
  bool in_mirror = false;
  bool in_image = false;  // 0 <= u <= width-1, 0 <= v <= height-1
  bool occluded = false;  // scene geometry or the camera body hides it
  bool visible = false;   // in_mirror && in_image && !occluded
};

struct BoardSightTruth {
  std::string board;                 // the board object's name
  std::vector<CornerTruth> corners;  // indexed like CheckerboardPattern::corner(k)
  int visible_count = 0;
};

struct SensorFrameTruth {
  std::string sensor;                   // "low" / "high"
  std::filesystem::path image;          // relative to the sequence folder
  std::vector<BoardSightTruth> boards;  // one per board in the scene, scene order
};

struct FrameTruth {
  int index = 0;
  double time = 0.0;
  Rigid3d world_from_rig;
  std::vector<SensorFrameTruth> sensors;  // rig order
};

struct SensorTruth {
  std::string name;
  SensorSpec spec;
  Rigid3d sensor_from_rig;
  Rigid3d sensor_from_camera;
  UnifiedCamera<double> unified;  // exact when the placement is nominal and k1 = k2 = 0
  bool unified_is_exact = false;
  double rim_radius_px = 0.0;  // radius of the image of the mirror rim
};

struct BoardTruth {
  std::string name;
  Rigid3d world_from_board;
  int inner_cols = 0, inner_rows = 0;
  double square = 0.0;
  std::vector<Eigen::Vector3d> corners_in_world;  // row-major, k = row * inner_cols + col
};

struct SequenceTruth {
  std::string scene, design, trajectory;
  std::vector<SensorTruth> sensors;
  bool has_high_from_low = false;
  Rigid3d high_from_low;
  std::vector<BoardTruth> boards;
  std::vector<FrameTruth> frames;
};

nlohmann::json to_json(const SequenceTruth& truth);
nlohmann::json pose_to_json(const Rigid3d& pose);  // {"rotation": {w,x,y,z}, "translation": [..]}
nlohmann::json unified_to_json(const UnifiedCamera<double>& camera);  // named parameters

}  // namespace omni3d::sim
