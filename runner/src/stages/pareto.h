#pragma once
// The Pareto front of a table of designs, every objective to be minimised: a design is on the
// front when no other is at least as good in every objective and better in one. Equal rows are
// all on the front (none is better than the other). NaN objectives are not allowed.
//
//   pareto_front({{1, 5}, {2, 2}, {3, 3}}) == {true, true, false}
#include <vector>

namespace omni3d::stages {

std::vector<bool> pareto_front(const std::vector<std::vector<double>>& objectives);

}  // namespace omni3d::stages
