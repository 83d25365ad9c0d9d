// `omni3d eval` as the pipelines layer runs it (pipelines/eval_report.h): two trajectories with a
// known answer read and scored, metrics.json and the reports written in one folder; a trajectory
// that cannot be read leaves no folder.
#include "omni3d/pipelines/eval_report.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "temp_dir.h"

namespace omni3d::pipelines {
namespace {

// Ten poses at t = k s along x, each `dx` beyond x = k / 2.
std::string line_tum(double dx) {
  std::ostringstream out;
  for (int k = 0; k < 10; ++k) out << k << ' ' << k / 2.0 + dx << " 0 0 0 0 0 1\n";
  return out.str();
}

TEST(RunEvalCommand, ScoresTheEstimateAndWritesTheFolderWhole) {
  const auto dir = fresh_temp_dir("eval_report_test");
  write_file_atomic(dir / "truth.tum", line_tum(0.0));
  write_file_atomic(dir / "est.tum", line_tum(0.25));
  EvalCommandOptions o;
  o.truth = (dir / "truth.tum").string();
  o.estimate = (dir / "est.tum").string();
  o.evaluation.alignment = eval::AlignmentKind::kNone;  // the offset stays: APE 0.25 m
  o.align = "none";
  o.out = (dir / "out").string();
  std::ostringstream log;
  run_eval_command(o, log);
  EXPECT_EQ(log.str().rfind("eval: 10 associated poses, none alignment", 0), 0u) << log.str();
  std::ifstream in(dir / "out" / "metrics.json");
  const nlohmann::json doc = nlohmann::json::parse(in);
  const nlohmann::json& stage = doc.at("stages").at(kEvalStage);
  EXPECT_EQ(stage.at("params").at("align"), "none");
  EXPECT_EQ(stage.at("metrics").at("poses").at("associated"), 10);
  EXPECT_NEAR(stage.at("metrics").at("ape").at("translation_m").at("rmse").get<double>(), 0.25,
              1e-12);
  EXPECT_NEAR(stage.at("metrics").at("rpe").at("translation_m").at("max").get<double>(), 0.0,
              1e-12);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "report.md"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "report.html"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / kEvalStage));  // no --plot: no figures

  o.out = (dir / "bad").string();
  o.estimate = (dir / "missing.tum").string();
  EXPECT_THROW(run_eval_command(o, log), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace omni3d::pipelines
