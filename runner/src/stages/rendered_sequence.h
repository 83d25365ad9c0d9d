#pragma once
// What the image stages share about an earlier render stage's folder (io/SEQUENCE.md): its image
// files per sensor, the boards the estimator is told to expect, multi-board detection over the
// frames, and (for SCORING only) the poses read back from truth.json.
//
//   const auto low = stages::frame_files(ctx.scenario_out_dir / "render", "low");
//   const auto boards = stages::read_expected_boards(params.at("boards"));
//   const auto found = stages::detect_boards(low, boards, camera, ctx.threads);
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "omni3d/board/multi_board.h"
#include "omni3d/io/config.h"
#include "omni3d/model/rigid3.h"
#include "omni3d/model/unified_camera.h"

namespace omni3d::stages {

// The images of sensor "low" (cam0) or "high" (cam1) of the sequence folder (read_sequence),
// in time order; InputError (naming `key`) when there are none.
std::vector<std::filesystem::path> frame_files(const std::filesystem::path& folder,
                                               const std::string& sensor, const ConfigNode& key);

// [{name, cols, rows, square}, ...]: the boards the estimator looks for (distinct sizes).
std::vector<ExpectedBoard> read_expected_boards(const ConfigNode& list);

// Every expected board in every image (read_image), with the exact model `camera` guiding the
// views; results in input order, the same for any thread count.
std::vector<MultiBoardDetection> detect_boards(const std::vector<std::filesystem::path>& images,
                                               const std::vector<ExpectedBoard>& boards,
                                               const UnifiedCamera<double>& camera, int threads);

// Scoring only: truth.json of a render folder, and a pose in its {"rotation", "translation"} form.
nlohmann::json read_truth(const std::filesystem::path& folder);
Rigid3d pose_from_json(const nlohmann::json& pose);

// Scoring only: the mean and largest distance (pixels) of detected corners from truth.json's
// exact pixels, over every found board of every image of `sensor`.
struct CornerAccuracy {
  double mean_px = 0, max_px = 0;
  int corners = 0;
};
CornerAccuracy corner_accuracy(const nlohmann::json& truth, const std::string& sensor,
                               const std::vector<ExpectedBoard>& boards,
                               const std::vector<MultiBoardDetection>& found);

}  // namespace omni3d::stages
