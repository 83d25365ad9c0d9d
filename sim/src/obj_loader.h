#pragma once
// A minimal Wavefront OBJ reader: `v x y z` and `f a b c ...` lines (1-based or negative indices,
// `a/b/c` forms accepted, polygons fanned); other lines are ignored. Errors name file:line.
#include <Eigen/Core>
#include <filesystem>
#include <vector>

namespace omni3d::sim {

void load_obj(const std::filesystem::path& file, double scale,
              std::vector<Eigen::Vector3f>* vertices,
              std::vector<Eigen::Matrix<unsigned, 3, 1>>* triangles);

}  // namespace omni3d::sim
