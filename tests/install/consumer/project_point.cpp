// Projects a point with omni3d's UnifiedCamera from an installed omni3d and checks it against
// the paper's equations 2-4 written out by hand (no distortion): exit 0 when they agree.
#include <omni3d/model/unified_camera.h>
#include <cmath>
#include <cstdio>

int main() {
  const double xi = 0.96, gamma_u = 350.0, gamma_v = -350.0, u0 = 511.5, v0 = 511.5;
  const auto camera = omni3d::UnifiedCamera<double>::ideal(xi, gamma_u, gamma_v, u0, v0);
  const Eigen::Vector3d point(1.0, 0.5, -0.2);
  Eigen::Vector2d px;
  if (!camera.project(point, &px)) {
    std::puts("project() rejected a point in the model's domain");
    return 1;
  }
  const Eigen::Vector3d s = point.normalized();  // eq 2
  const double u = gamma_u * s.x() / (s.z() + xi) + u0, v = gamma_v * s.y() / (s.z() + xi) + v0;
  std::printf(
      "omni3d::UnifiedCamera projects (1, 0.5, -0.2) to (%.9f, %.9f); eqs 2-4: (%.9f, %.9f)\n",
      px.x(), px.y(), u, v);
  return std::abs(px.x() - u) < 1e-9 && std::abs(px.y() - v) < 1e-9 ? 0 : 1;
}
