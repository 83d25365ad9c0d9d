// The design study's Pareto front (runner/src/stages/pareto.h) against a brute-force front on
// small synthetic tables, and the design_answer stage on a synthetic study (two echo sweeps)
// against the same brute force: its front, the designs that meet the target, its table.
#include "pareto.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "omni3d/io/atomic_file.h"
#include "omni3d/runner/run.h"
#include "omni3d/runner/scenario.h"

namespace omni3d {
namespace {

namespace fs = std::filesystem;
using Table = std::vector<std::vector<double>>;

// Row i is on the front when no row j is <= it everywhere and < somewhere: every pair compared.
std::vector<bool> brute_force_front(const Table& rows) {
  std::vector<bool> front(rows.size(), true);
  for (size_t i = 0; i < rows.size(); ++i) {
    for (size_t j = 0; j < rows.size(); ++j) {
      bool no_worse = true, better = false;
      for (size_t k = 0; k < rows[i].size(); ++k) {
        no_worse = no_worse && rows[j][k] <= rows[i][k];
        better = better || rows[j][k] < rows[i][k];
      }
      if (no_worse && better) front[i] = false;
    }
  }
  return front;
}

TEST(ParetoFront, SmallExamples) {
  EXPECT_EQ(stages::pareto_front({{1, 5}, {2, 2}, {3, 3}}), (std::vector<bool>{true, true, false}));
  EXPECT_EQ(stages::pareto_front({{1, 1}, {1, 1}}), (std::vector<bool>{true, true}));   // equal
  EXPECT_EQ(stages::pareto_front({{1, 2}, {1, 3}}), (std::vector<bool>{true, false}));  // a tie
  EXPECT_TRUE(stages::pareto_front({}).empty());
}

TEST(ParetoFront, AgreesWithTheBruteForceOnRandomTablesWithTies) {
  for (unsigned seed = 0; seed < 300; ++seed) {
    std::mt19937 rng(seed);
    const int rows = 1 + static_cast<int>(rng() % 30), objectives = 1 + static_cast<int>(rng() % 4);
    std::uniform_int_distribution<int> value(0, 4);  // few values: many ties and equal rows
    Table table(static_cast<size_t>(rows), std::vector<double>(static_cast<size_t>(objectives)));
    for (auto& row : table) {
      for (double& v : row) v = value(rng) * 0.5;
    }
    ASSERT_EQ(stages::pareto_front(table), brute_force_front(table)) << "seed " << seed;
  }
}

// A synthetic study: designs s<i>_k<j> (size i, kind j) with an error each, a second sweep with
// a calibration figure per kind; the answer's front over (error, calibration, size) and the
// designs meeting error <= 3 and calibration <= 0.5 must be the brute force's.
TEST(DesignAnswer, FrontAndTargetOfASyntheticStudyAreTheBruteForces) {
  const fs::path dir = fs::temp_directory_path() / ("omni3d_pareto_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::mt19937 rng(4);
  std::uniform_int_distribution<int> tenths(0, 60);
  std::ostringstream yaml;
  yaml << "name: study\nseed: 1\nstages:\n  - name: designs\n    type: echo\n"
       << "    params: {metrics: {err: 0, size: 0}}\n    sweep:\n      variants:\n";
  std::vector<std::string> labels;
  Table table;
  const double calib[] = {0.2, 0.9, 0.4};
  for (int size = 1; size <= 3; ++size) {
    for (int kind = 1; kind <= 3; ++kind) {
      const double err = tenths(rng) / 10.0;
      labels.push_back("s" + std::to_string(size) + "_k" + std::to_string(kind));
      yaml << "        - {label: " << labels.back() << ", set: {metrics.err: " << err
           << ", metrics.size: " << size << "}}\n";
      table.push_back({err, calib[kind - 1], static_cast<double>(size)});
    }
  }
  yaml << "  - name: calib\n    type: echo\n    params: {metrics: {px: 0}}\n    sweep:\n"
       << "      variants:\n";
  for (int kind = 1; kind <= 3; ++kind) {
    yaml << "        - {label: k" << kind << ", set: {metrics.px: " << calib[kind - 1] << "}}\n";
  }
  yaml << "  - name: answer\n    type: design_answer\n    params:\n      designs: designs\n"
       << "      figures:\n        - {name: err, stage: designs, metric: err, max: 3}\n"
       << "        - {name: px, stage: calib, metric: px, max: 0.5}\n"
       << "      parameters:\n        - {name: size, key: metrics.size, minimise: true}\n";
  std::ofstream(dir / "study.yaml") << yaml.str();
  RunOptions options;
  options.out_dir = dir / "out";
  run_scenario(load_scenario(dir / "study.yaml"), options);
  const auto metrics =
      nlohmann::json::parse(read_text_file(dir / "out/study/metrics.json"))["stages"]["answer"];
  const std::vector<bool> front = brute_force_front(table);
  int meeting = 0, on_front = 0;
  for (size_t i = 0; i < labels.size(); ++i) {
    const bool meets = table[i][0] <= 3 && table[i][1] <= 0.5;
    meeting += meets;
    on_front += front[i];
    EXPECT_EQ(metrics["metrics"]["on_front"][labels[i]], front[i] ? 1 : 0) << labels[i];
    EXPECT_EQ(metrics["metrics"]["target_met"][labels[i]], meets ? 1 : 0) << labels[i];
  }
  EXPECT_EQ(metrics["metrics"]["meeting_target"], meeting);
  EXPECT_EQ(metrics["metrics"]["front_size"], on_front);
  EXPECT_EQ(metrics["tables"][1]["rows"].size(), static_cast<size_t>(on_front));
  // Every design: label, size, err, px, the largest figure over its bound, meets, on the front.
  const auto& every = metrics["tables"][2]["rows"];
  ASSERT_EQ(every.size(), labels.size());
  for (size_t i = 0; i < labels.size(); ++i) {
    EXPECT_EQ(every[i][0], labels[i]);
    EXPECT_DOUBLE_EQ(every[i][4].get<double>(), std::max(table[i][0] / 3, table[i][1] / 0.5));
  }
  EXPECT_TRUE(fs::is_regular_file(dir / "out/study/answer/pareto_front.png"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace omni3d
