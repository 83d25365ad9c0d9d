#pragma once
// The 180-degree order ambiguity of a board with cols + rows even (8x6, 9x7; board/board.h): the
// pattern looks the same turned by half a turn about its normal, so the detector may number a
// board's corners from either end, independently in each image. Calibration of one sensor does
// not care (each view has its own pose); a pair of images does: when the two images number the
// board from opposite ends, the pair's relative pose high_from_low is off by a half turn.
//
// Resolution from the data: for each ambiguous view, the board's pose in each sensor
// (estimate_board_pose) gives high_from_low = high_from_board * low_from_board^-1 for the high
// corners as detected and for them reversed (k -> N - 1 - k: the half turn). The two candidates
// differ by a half turn, so they cannot both agree with
//   - a prior high_from_low (a --rig file, a known design), when given: the candidate with the
//     smaller rotation from the prior wins (then the translation, for a tie);
//   - else with the other views: the candidate (of any view; unambiguous views offer one) that the
//     other views' nearest candidates agree with best (sum of rotation angles) is the reference,
//     and each view takes its candidate nearest to it. A single ambiguous view with nothing to
//     agree with takes the candidate with the shorter translation (the sensors of a rig are a
//     few centimetres apart, the wrong candidate about twice the board's distance).
//
//   std::vector<StereoView> views = ...;   // views[i].order_ambiguous set by the detector
//   BoardOrderReport r = resolve_board_orders(low, high, std::nullopt, &views);
//   // r.reversed[i]: view i's high corners were reversed; r.note says how it was decided
#include <optional>
#include <string>
#include <vector>

#include "omni3d/model/rigid3.h"
#include "omni3d/model/unified_camera.h"
#include "omni3d/stereo/stereo_calibration.h"

namespace omni3d {

struct BoardOrderReport {
  std::vector<bool> reversed;  // per view: its corners_high were reversed
  int ambiguous = 0;           // views whose order was ambiguous
  std::string note;            // how the order was decided (empty when nothing was ambiguous)
};

// Reverses corners_high of the ambiguous views (order_ambiguous) whose reversal agrees better,
// as above, and clears their order_ambiguous. Throws EstimationError naming a view whose board
// pose cannot be estimated.
BoardOrderReport resolve_board_orders(const UnifiedCamera<double>& low,
                                      const UnifiedCamera<double>& high,
                                      const std::optional<Rigid3d>& prior_high_from_low,
                                      std::vector<StereoView>* views);

}  // namespace omni3d
