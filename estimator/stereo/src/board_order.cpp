#include "omni3d/stereo/board_order.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <tuple>

#include "omni3d/board/board_pose.h"
#include "omni3d/io/error.h"

namespace omni3d {
namespace {

// A view's high_from_low for its high corners as they are ([0]) and reversed ([1], ambiguous
// views only).
std::vector<Rigid3d> candidates(const UnifiedCamera<double>& low, const UnifiedCamera<double>& high,
                                const StereoView& view) {
  try {
    const Rigid3d board_from_low =
        estimate_board_pose(low, view.corners_low, view.board_points).inverse();
    std::vector<Rigid3d> out = {estimate_board_pose(high, view.corners_high, view.board_points) *
                                board_from_low};
    if (view.order_ambiguous) {
      std::vector<Eigen::Vector2d> reversed(view.corners_high.rbegin(), view.corners_high.rend());
      out.push_back(estimate_board_pose(high, reversed, view.board_points) * board_from_low);
    }
    return out;
  } catch (const EstimationError& e) {
    throw EstimationError("board order: view '" + view.name + "': " + e.what());
  }
}

// Disagreement of two relative poses: the rotation angle, then (much smaller weight) the
// translation, so that ties in rotation are broken by position.
double disagreement(const Rigid3d& a, const Rigid3d& b) {
  return rotation_angle_between(a, b) + 1e-3 * (a.translation - b.translation).norm();
}

size_t nearest(const std::vector<Rigid3d>& options, const Rigid3d& reference) {
  size_t best = 0;
  for (size_t c = 1; c < options.size(); ++c) {
    if (disagreement(options[c], reference) < disagreement(options[best], reference)) best = c;
  }
  return best;
}

// The reference pose: the candidate the other views agree with best.
Rigid3d consensus(const std::vector<std::vector<Rigid3d>>& all) {
  double best_score = std::numeric_limits<double>::infinity();
  Rigid3d best;
  for (size_t i = 0; i < all.size(); ++i) {
    for (const Rigid3d& reference : all[i]) {
      double score = 0;
      for (size_t j = 0; j < all.size(); ++j) {
        if (j != i) score += disagreement(all[j][nearest(all[j], reference)], reference);
      }
      if (score < best_score) std::tie(best_score, best) = std::make_pair(score, reference);
    }
  }
  return best;
}

}  // namespace

BoardOrderReport resolve_board_orders(const UnifiedCamera<double>& low,
                                      const UnifiedCamera<double>& high,
                                      const std::optional<Rigid3d>& prior_high_from_low,
                                      std::vector<StereoView>* views) {
  BoardOrderReport report;
  report.reversed.assign(views->size(), false);
  for (const StereoView& v : *views) report.ambiguous += v.order_ambiguous;
  if (report.ambiguous == 0) return report;
  std::vector<std::vector<Rigid3d>> all;
  for (const StereoView& v : *views) all.push_back(candidates(low, high, v));
  std::ostringstream note;
  note << report.ambiguous << " of " << views->size()
       << " views with the 180-degree corner order ambiguous (cols + rows even), decided by ";
  Rigid3d reference;
  if (prior_high_from_low) {
    reference = *prior_high_from_low;
    note << "the prior high_from_low";
  } else if (views->size() > 1) {
    reference = consensus(all);
    note << "the agreement of the views' relative poses";
  } else {
    const std::vector<Rigid3d>& only = all[0];
    reference = only[only.size() > 1 && only[1].translation.norm() < only[0].translation.norm()];
    note << "the shorter baseline (one view: nothing to agree with)";
  }
  int count = 0;
  double worst_deg = 0;
  for (size_t i = 0; i < views->size(); ++i) {
    StereoView& v = (*views)[i];
    const size_t chosen = nearest(all[i], reference);
    worst_deg = std::max(worst_deg, rotation_angle_between(all[i][chosen], reference) * 180 / M_PI);
    if (!v.order_ambiguous) continue;
    v.order_ambiguous = false;
    if (chosen == 1) {
      std::reverse(v.corners_high.begin(), v.corners_high.end());
      report.reversed[i] = true;
      ++count;
    }
  }
  note << "; " << count << " reversed; largest rotation from the reference " << worst_deg << " deg";
  report.note = note.str();
  return report;
}

}  // namespace omni3d
