#include "omni3d/reports/figures.h"

#include <spawn.h>
#include <sys/wait.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "figures_script.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/reports/report.h"

extern char** environ;

namespace omni3d::reports {

bool has_figures(const nlohmann::json& metrics) {
  if (!metrics.contains("stages")) return false;
  for (const nlohmann::json& stage : metrics["stages"]) {
    if (stage.contains("figures") && !stage["figures"].empty()) return true;
  }
  return false;
}

void draw_figures(const std::filesystem::path& scenario_dir, const nlohmann::json& metrics) {
  if (!has_figures(metrics)) return;
  std::vector<std::string> args = {OMNI3D_PYTHON, "-c", kFiguresScript, scenario_dir.string()};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  int status = 0;
  const int spawned = posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ);
  if (spawned != 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status) ||
      WEXITSTATUS(status) != 0) {
    throw std::runtime_error("drawing the figures of " + scenario_dir.string() + " with " +
                             args[0] + " (reports/plots/figures.py) failed" +
                             (spawned != 0 ? " (cannot start it)" : ""));
  }
}

nlohmann::json write_report_folder(const std::filesystem::path& dir,
                                   const nlohmann::json& metrics) {
  write_json_atomic(dir / "metrics.json", metrics);
  const nlohmann::json written = nlohmann::json::parse(read_text_file(dir / "metrics.json"));
  draw_figures(dir, written);
  write_file_atomic(dir / "report.md", markdown_report(written));
  write_file_atomic(dir / "report.html", html_report(written));
  return written;
}

}  // namespace omni3d::reports
