#include "omni3d/reports/figure_data.h"

#include "omni3d/io/atomic_file.h"

namespace omni3d::reports {

nlohmann::json points_json(const std::vector<Eigen::Vector2d>& points) {
  nlohmann::json out = nlohmann::json::array();
  for (const Eigen::Vector2d& p : points) out.push_back({p.x(), p.y()});
  return out;
}

nlohmann::json figure(const std::filesystem::path& out_dir, const std::string& name,
                      const std::string& title, const std::string& caption,
                      const nlohmann::json& panels) {
  const std::string data = "fig_" + name + ".json";
  // A single panel given as {panel} arrives as the object itself (brace elision).
  const nlohmann::json list = panels.is_array() ? panels : nlohmann::json::array({panels});
  write_json_atomic(out_dir / data, {{"panels", list}});
  return {{"name", name}, {"title", title}, {"caption", caption}, {"data", data}};
}

std::string relative_to(const std::filesystem::path& file, const std::filesystem::path& out_dir) {
  // Both made absolute first: a sequence lists its images by absolute paths, `--out` is often
  // relative, and lexically_relative of the two is empty (./scripts/reproduce.sh's Fig 14 failed).
  const std::filesystem::path from = std::filesystem::absolute(out_dir).lexically_normal();
  return std::filesystem::absolute(file)
      .lexically_normal()
      .lexically_relative(from)
      .generic_string();
}

}  // namespace omni3d::reports
