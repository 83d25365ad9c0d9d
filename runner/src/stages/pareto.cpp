#include "pareto.h"

#include <algorithm>
#include <numeric>

namespace omni3d::stages {
namespace {

bool dominates(const std::vector<double>& a, const std::vector<double>& b) {
  bool better = false;
  for (size_t k = 0; k < a.size(); ++k) {
    if (a[k] > b[k]) return false;
    better = better || a[k] < b[k];
  }
  return better;
}

}  // namespace

// Simple cull in lexicographic order: a row can only be dominated by a row that sorts before it,
// and a row dominated by one off the front is dominated by that row's dominator on the front, so
// each row is compared with the front found so far only.
std::vector<bool> pareto_front(const std::vector<std::vector<double>>& objectives) {
  std::vector<size_t> order(objectives.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return objectives[a] < objectives[b]; });
  std::vector<size_t> front;
  for (size_t i : order) {
    const bool dominated = std::any_of(front.begin(), front.end(), [&](size_t f) {
      return dominates(objectives[f], objectives[i]);
    });
    if (!dominated) front.push_back(i);
  }
  std::vector<bool> on_front(objectives.size(), false);
  for (size_t i : front) on_front[i] = true;
  return on_front;
}

}  // namespace omni3d::stages
