// The scenario runner: schema errors name file:line:key, checks fail loudly, nothing partial is
// left behind, and the same scenario gives the same bytes.
#include <gtest/gtest.h>
#include <unistd.h>
#include <algorithm>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <tuple>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/reports/report.h"
#include "omni3d/runner/run.h"
#include "omni3d/runner/scenario.h"

namespace omni3d {
namespace {
namespace fs = std::filesystem;

class RunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("omni3d_runner_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path file = dir_ / name;
    std::ofstream(file) << text;
    return file;
  }

  // Expects load_scenario to fail with an error at `line` about `key`.
  void expect_load_error(const std::string& text, int line, const std::string& key,
                         const std::string& message_part) {
    const fs::path file = write("bad.yaml", text);
    try {
      load_scenario(file);
      FAIL() << "no error for:\n" << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), file.string());
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_NE(std::string(e.what()).find(message_part), std::string::npos) << e.what();
      const std::string prefix = file.string() + ":" + std::to_string(line) + ": " + key;
      EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
    }
  }

  // Expects running `s` to fail with an InputError at `key` (and `line` when > 0).
  void expect_run_error(const Scenario& s, int line, const std::string& key,
                        const std::string& message_part = "") {
    RunOptions options;
    options.out_dir = dir_ / "out";
    try {
      run_scenario(s, options);
      FAIL() << "no error";
    } catch (const InputError& e) {
      if (line > 0) {
        EXPECT_EQ(e.line(), line) << e.what();
      }
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_NE(std::string(e.what()).find(message_part), std::string::npos) << e.what();
    }
  }

  // Runs the command line; returns its exit status.
  int run_cli(const std::string& args) {
    const std::string command = std::string(OMNI3D_BINARY_DIR) + "/apps/omni3d " + args + " >" +
                                (dir_ / "stdout.txt").string() + " 2>" +
                                (dir_ / "stderr.txt").string();
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  // Nothing named like the scenario's output, finished or partial, exists under out/.
  void expect_no_output(const std::string& scenario_name) {
    if (!fs::exists(dir_ / "out")) return;
    for (const auto& entry : fs::directory_iterator(dir_ / "out")) {
      EXPECT_EQ(entry.path().filename().string().rfind(scenario_name, 0), std::string::npos)
          << "left behind: " << entry.path();
    }
  }

  fs::path dir_;
};

const char* kGood = R"(name: demo
description: "two numbers"
seed: 7
stages:
  - name: numbers
    type: echo
    params:
      metrics: {a: 1.5, nested: {b: 2.0e-7}}
checks:
  - metric: numbers.a
    max: 2
    why: "a is small"
  - metric: numbers.nested.b
    min: 0
    max: 1.0e-6
)";

TEST_F(RunnerTest, LoadsAGoodScenario) {
  const Scenario s = load_scenario(write("good.yaml", kGood));
  EXPECT_EQ(s.name, "demo");
  EXPECT_EQ(s.seed, 7u);
  ASSERT_EQ(s.stages.size(), 1u);
  EXPECT_EQ(s.stages[0].type, "echo");
  ASSERT_EQ(s.checks.size(), 2u);
  EXPECT_EQ(*s.checks[0].max, 2.0);
  EXPECT_FALSE(s.checks[0].min.has_value());
  EXPECT_EQ(*s.checks[1].min, 0.0);
}

TEST_F(RunnerTest, MalformedYamlNamesFileAndLine) {
  const fs::path file = write("bad.yaml", "name: demo\nseed: 1\nstages: [\n  {name: a\n");
  try {
    load_scenario(file);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_GT(e.line(), 0);
    EXPECT_NE(std::string(e.what()).find("malformed YAML"), std::string::npos) << e.what();
  }
}

TEST_F(RunnerTest, UnknownTopLevelKey) {
  expect_load_error("name: demo\nseed: 1\ncolour: red\nstages: []\n", 3, "colour", "unknown key");
}

TEST_F(RunnerTest, UnknownKeyWithABlockValueNamesTheKeyLine) {
  expect_load_error("name: demo\nseed: 1\ncolour:\n  r: 1\n  g: 0\nstages: []\n", 3, "colour",
                    "unknown key");
}

TEST_F(RunnerTest, UnknownStageKey) {
  expect_load_error("name: demo\nseed: 1\nstages:\n  - name: a\n    typ: echo\n", 5,
                    "stages[0].typ", "unknown key");
}

TEST_F(RunnerTest, MissingKey) {
  expect_load_error("name: demo\nstages:\n  - {name: a, type: echo}\n", 1, "seed",
                    "required key is missing");
}

TEST_F(RunnerTest, UnknownStageType) {
  expect_load_error("name: demo\nseed: 1\nstages:\n  - name: a\n    type: ech\n", 5,
                    "stages[0].type", "unknown stage type 'ech'");
}

TEST_F(RunnerTest, DuplicateStageName) {
  expect_load_error(
      "name: demo\nseed: 1\nstages:\n  - {name: a, type: echo}\n  - {name: a, type: echo}\n", 5,
      "stages[1].name", "duplicate");
}

TEST_F(RunnerTest, BadThresholdValue) {
  expect_load_error(
      "name: demo\nseed: 1\nstages:\n  - {name: a, type: echo}\nchecks:\n  - metric: a.x\n"
      "    max: lots\n",
      7, "checks[0].max", "expected a number");
}

TEST_F(RunnerTest, CheckWithoutThreshold) {
  expect_load_error(
      "name: demo\nseed: 1\nstages:\n  - {name: a, type: echo}\nchecks:\n  - metric: a.x\n", 6,
      "checks[0]", "needs a threshold");
}

TEST_F(RunnerTest, CheckOfUnknownStage) {
  expect_load_error(
      "name: demo\nseed: 1\nstages:\n  - {name: a, type: echo}\nchecks:\n  - metric: b.x\n"
      "    max: 1\n",
      6, "checks[0].metric", "no stage named 'b'");
}

TEST_F(RunnerTest, InvalidScenarioName) {
  expect_load_error("name: ../escape\nseed: 1\nstages:\n  - {name: a, type: echo}\n", 1, "name",
                    "not a valid name");
}

TEST_F(RunnerTest, UnknownStageParamIsAnErrorAndLeavesNothing) {
  const Scenario s =
      load_scenario(write("s.yaml",
                          "name: demo\nseed: 1\nstages:\n  - name: a\n    type: echo\n    params:\n"
                          "      metrics: {x: 1}\n      metricz: {y: 2}\n"));
  RunOptions options;
  options.out_dir = dir_ / "out";
  try {
    run_scenario(s, options);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 8) << e.what();
    EXPECT_EQ(e.key(), "stages[0].params.metricz") << e.what();
  }
  expect_no_output("demo");
}

// The check pass: every stage of every scenario has its parameters read and checked first.
TEST_F(RunnerTest, BadParamsOfALaterStageAreReportedBeforeAnyStageRuns) {
  // Stage a would fail when run (EstimationError); stage b has a typo: the typo is reported.
  const Scenario s =
      load_scenario(write("s.yaml",
                          "name: demo\nseed: 1\nstages:\n  - name: a\n    type: echo\n    params:\n"
                          "      metrics: {x: 1}\n      fail: \"would have run\"\n"
                          "  - name: b\n    type: echo\n    params:\n"
                          "      metrics: {x: 1}\n      metricz: {y: 2}\n"));
  expect_run_error(s, 13, "stages[1].params.metricz", "unknown key");
  expect_no_output("demo");
}

TEST_F(RunnerTest, BadParamsOfALaterScenarioStopTheRunBeforeTheFirstScenarioIsWritten) {
  const Scenario good = load_scenario(write("good.yaml", kGood));
  const Scenario bad =
      load_scenario(write("bad.yaml",
                          "name: later\nseed: 1\nstages:\n  - name: a\n    type: echo\n"
                          "    params:\n      metrics: {x: 1}\n      metricz: {y: 2}\n"));
  RunOptions options;
  options.out_dir = dir_ / "out";
  EXPECT_THROW(run_scenarios({good, bad}, options), InputError);
  expect_no_output("demo");
  expect_no_output("later");
}

TEST_F(RunnerTest, NegativeNoiseIsRefusedBeforeAnyStageRuns) {
  std::string text =
      read_text_file(fs::path(OMNI3D_SOURCE_DIR) / "scenarios/paper/table3_relpose.yaml");
  const std::string noisy = "noise_px: 0.2";
  text.replace(text.find(noisy), noisy.size(), "noise_px: -1");
  const Scenario s = load_scenario(write("noise.yaml", text));
  expect_run_error(s, 0, "stages[1].params.noise_px", "must be in [0, 100], got -1");
  expect_no_output("table3_relpose");
}

// Issue 25's stage: its placements and keys are checked before any stage runs, naming file, line
// and key.
TEST_F(RunnerTest, PhysicalCalibrationParamsAreCheckedBeforeAnyStageRuns) {
  const std::string good = read_text_file(fs::path(OMNI3D_SOURCE_DIR) /
                                          "scenarios/model/physical_calibration_small.yaml");
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    return text;
  };
  const auto line_of = [&](const std::string& text, const std::string& part) {
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + text.find(part), '\n'));
  };
  const std::string far = with("offset_mm: [3, 0, 0]", "offset_mm: [30, 0, 0]");
  expect_run_error(load_scenario(write("far.yaml", far)), line_of(far, "[30, 0, 0]"),
                   "stages[0].params.placements[2].offset_mm", "each must be in [-10, 10]");
  const std::string twice = with("name: across_3mm,", "name: nominal,");
  expect_run_error(load_scenario(write("twice.yaml", twice)), 0,
                   "stages[0].params.placements[2].name", "listed twice");
  expect_run_error(load_scenario(write("tilt.yaml", with("tilt_deg: [0.5, 0]", "tilt_deg: [0.5]"))),
                   0, "stages[0].params.placements[1].tilt_deg");
  expect_run_error(load_scenario(write("sigma.yaml", with("rim_sigma_px: 0.1", "rim_sigma_px: 0"))),
                   0, "stages[0].params.rim_sigma_px", "must be in (0, 100]");
  expect_run_error(load_scenario(write("typo.yaml", with("views: 24", "view: 24"))), 0,
                   "stages[0].params.views");
  expect_no_output("physical_calibration_small");
}

// Issue 25 parts 3 and 4: the triangulation and tolerance stages' keys are checked before any
// stage runs, naming the key.
TEST_F(RunnerTest, PhysicalTriangulationAndToleranceParamsAreCheckedBeforeAnyStageRuns) {
  const auto with = [&](const char* file, const std::string& from, const std::string& to) {
    std::string text = read_text_file(fs::path(OMNI3D_SOURCE_DIR) / file);
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    return text;
  };
  const char* triangulation = "scenarios/model/physical_triangulation_small.yaml";
  expect_run_error(
      load_scenario(
          write("even.yaml", with(triangulation, "{cols: 9, rows: 6, square: 0.04, centre: [0.80",
                                  "{cols: 8, rows: 6, square: 0.04, centre: [0.80"))),
      0, "stages[0].params.pairs", "ambiguous order");
  expect_run_error(load_scenario(write("noise.yaml", with(triangulation, "grid_noise_px: 0.0",
                                                          "grid_noise_px: -1"))),
                   0, "stages[0].params.grid_noise_px", "must be in [0, 100]");
  expect_run_error(
      load_scenario(write("base.yaml", with(triangulation, "baseline: 0.10", "baseline: 0"))), 0,
      "stages[0].params.baseline");
  expect_no_output("physical_triangulation_small");
  const char* design = "scenarios/design/design_tolerances.yaml";
  expect_run_error(load_scenario(write("frames.yaml", with(design, "frames: [fixed, free]",
                                                           "frames: [fixed, loose]"))),
                   0, "stages[0].params.frames[1]");
  expect_run_error(load_scenario(write("steps.yaml", with(design, "steps: 10", "steps: 0"))), 0,
                   "stages[0].params.steps", "must be in [1, 40]");
  expect_run_error(
      load_scenario(write("tilt.yaml", with(design, "max_tilt_deg: 5", "max_tilt_deg: 30"))), 0,
      "stages[0].params.max_tilt_deg", "must be in (0, 10]");
  expect_no_output("design_tolerances");
}

TEST_F(RunnerTest, ThreadsAboveTheLimitAreRefusedBeforeStaging) {
  const Scenario s = load_scenario(write("good.yaml", kGood));
  RunOptions options;
  options.out_dir = dir_ / "out";
  options.threads = 40000;
  EXPECT_THROW(run_scenario(s, options), InputError);
  expect_no_output("demo");
}

TEST_F(RunnerTest, FailingStageLeavesNoPartialOutput) {
  const Scenario s =
      load_scenario(write("s.yaml",
                          "name: demo\nseed: 1\nstages:\n  - name: a\n    type: echo\n    params:\n"
                          "      metrics: {x: 1}\n  - name: b\n    type: echo\n    params:\n"
                          "      metrics: {x: 1}\n      fail: \"degenerate\"\n"));
  RunOptions options;
  options.out_dir = dir_ / "out";
  EXPECT_THROW(run_scenario(s, options), EstimationError);
  expect_no_output("demo");
}

TEST_F(RunnerTest, WritesMetricsReportsAndJunit) {
  const Scenario s = load_scenario(write("good.yaml", kGood));
  RunOptions options;
  options.out_dir = dir_ / "out";
  options.check = true;
  const ScenarioOutcome outcome = run_scenario(s, options);
  EXPECT_EQ(outcome.checks_run, 2);
  EXPECT_EQ(outcome.checks_failed, 0);
  const fs::path out = dir_ / "out" / "demo";
  for (const char* f :
       {"metrics.json", "report.md", "report.html", "junit.xml", "numbers/echo.json"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  const auto metrics = nlohmann::json::parse(read_text_file(out / "metrics.json"));
  EXPECT_EQ(metrics["scenario"], "demo");
  EXPECT_EQ(metrics["stages"]["numbers"]["metrics"]["a"], 1.5);
  EXPECT_EQ(metrics["stages"]["numbers"]["type"], "echo");
  const std::string report = read_text_file(out / "report.md");
  EXPECT_NE(report.find("| numbers.a | 1.5 |"), std::string::npos) << report;
  EXPECT_NE(report.find("2 of 2 checks passed"), std::string::npos) << report;
  EXPECT_EQ(read_text_file(out / "junit.xml").find("<failure"), std::string::npos);
}

TEST_F(RunnerTest, SameScenarioSameBytes) {
  const Scenario s = load_scenario(write("good.yaml", kGood));
  RunOptions options;
  options.check = true;
  options.out_dir = dir_ / "out1";
  run_scenario(s, options);
  options.out_dir = dir_ / "out2";
  options.threads = 1;
  run_scenario(s, options);
  for (const char* f : {"metrics.json", "report.md", "report.html", "junit.xml"}) {
    EXPECT_EQ(read_text_file(dir_ / "out1/demo" / f), read_text_file(dir_ / "out2/demo" / f)) << f;
  }
}

const char* kSweep = R"(name: sweep
seed: 2
stages:
  - name: one
    type: echo
    params:
      metrics: {a: 1.5, nested: {b: 2.0}}
    sweep:
      key: metrics.a
      values: [1, 2, 3]
      labels: [small, mid, large]
      table: [a, nested.b]
  - name: many
    type: echo
    params:
      metrics: {a: 1.5, nested: {b: 2.0}}
    sweep:
      variants:
        - {label: x, set: {metrics.a: 7, metrics.nested: {b: 9}}}
        - {label: y, set: {metrics.nested.b: 4}}
checks:
  - metric: one.variants.mid.a
    min: 2
    max: 2
)";

TEST_F(RunnerTest, SweepRunsTheStageOncePerVariant) {
  const Scenario s = load_scenario(write("sweep.yaml", kSweep));
  RunOptions options;
  options.out_dir = dir_ / "out";
  options.check = true;
  const ScenarioOutcome outcome = run_scenario(s, options);
  EXPECT_EQ(outcome.checks_failed, 0);
  const fs::path out = dir_ / "out" / "sweep";
  const auto metrics = nlohmann::json::parse(read_text_file(out / "metrics.json"));
  const auto& one = metrics["stages"]["one"]["metrics"]["variants"];
  EXPECT_EQ(one["small"]["a"], 1.0);
  EXPECT_EQ(one["large"]["a"], 3.0);
  EXPECT_EQ(one["large"]["nested"]["b"], 2.0);  // what the variant does not set is unchanged
  const auto& many = metrics["stages"]["many"]["metrics"]["variants"];
  EXPECT_EQ(many["x"]["a"], 7.0);
  EXPECT_EQ(many["x"]["nested"]["b"], 9.0);
  EXPECT_EQ(many["y"]["a"], 1.5);
  EXPECT_EQ(many["y"]["nested"]["b"], 4.0);
  for (const char* f : {"one/small/echo.json", "one/large/echo.json", "many/y/echo.json"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  const std::string report = read_text_file(out / "report.md");
  EXPECT_NE(report.find("| mid | 2 | 2 | 2 |"), std::string::npos) << report;
}

// Every file below `root`, relative path -> bytes.
std::map<std::string, std::string> folder_bytes(const fs::path& root) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file()) out[fs::relative(e.path(), root).string()] = read_text_file(e.path());
  }
  return out;
}

// Runs every variant of `s` as a separate task into `cache` (what a job array does).
void run_variant_tasks(const Scenario& s, const fs::path& cache, const fs::path& out) {
  const size_t n = list_variants(s).size();
  for (size_t k = 0; k < n; ++k) {
    RunOptions task;
    task.out_dir = out;
    task.variant_cache = cache;
    task.only_variant = static_cast<int>(k);
    run_scenarios({s}, task);
  }
}

TEST_F(RunnerTest, VariantTasksMergeIntoTheSameBytesAsALocalRun) {
  const Scenario s = load_scenario(write("sweep.yaml", kSweep));
  const std::vector<VariantRef> variants = list_variants(s);
  ASSERT_EQ(variants.size(), 5u);
  EXPECT_EQ(variants[3].stage, "many");
  EXPECT_EQ(variants[3].label, "x");
  RunOptions local;
  local.out_dir = dir_ / "local";
  local.check = true;
  run_scenarios({s}, local);

  const fs::path cache = dir_ / "cache";
  run_variant_tasks(s, cache, dir_ / "merged");
  EXPECT_FALSE(fs::exists(dir_ / "merged")) << "a task writes no scenario output";
  for (const auto& e : fs::directory_iterator(cache / "sweep")) {
    EXPECT_TRUE(e.path().filename() == "one" || e.path().filename() == "many") << e.path();
  }
  EXPECT_TRUE(fs::exists(cache / "sweep/many/y/output/echo.json"));

  RunOptions merge = local;
  merge.out_dir = dir_ / "merged";
  merge.variant_cache = cache;
  run_scenarios({s}, merge);
  EXPECT_EQ(folder_bytes(dir_ / "local"), folder_bytes(dir_ / "merged"));

  // The merge takes the stored variants rather than running them again.
  write_file_atomic(cache / "sweep/one/mid/output/echo.json", "stored\n");
  merge.out_dir = dir_ / "merged2";
  run_scenarios({s}, merge);
  EXPECT_EQ(read_text_file(dir_ / "merged2/sweep/one/mid/echo.json"), "stored\n");
}

// Two swept stages of 5 and 4 variants: the echo, and triangulation on exact projections (a real
// stage with random draws), then a target and checks.
const char* kThreadsSweep = R"(name: threads
seed: 5
stages:
  - name: echo
    type: echo
    params:
      metrics: {a: 1.5, nested: {b: 2.0}}
    sweep:
      key: metrics.a
      values: [1, 2, 3, 4, 5]
      table: [a, nested.b]
  - name: designs
    type: triangulation_distance
    params:
      sensor:
        mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.030}
        camera: {focal_px: 1350, width: 1024, height: 1024, principal_point: [511.5, 511.5]}
      baseline: 0.10
      noise_px: 0.2
      distances: [1, 5]
      azimuths: 4
      elevation_deg: -10
      trials: 3
    sweep:
      product:
        - {key: baseline, values: [0.10, 0.20], labels: [b10, b20]}
        - {key: noise_px, values: [0.2, 0.5], labels: [n02, n05]}
      table: [d1m.optimal_mean_pct, d5m.optimal_mean_pct]
      target: {metric: d5m.optimal_mean_pct, max: 3.0}
checks:
  - metric: designs.variants.b20_n02.d5m.optimal_mean_pct
    max: 3
)";

TEST_F(RunnerTest, SweepOnTwoThreadsWritesTheSameBytesAsOnOne) {
  const Scenario s = load_scenario(write("threads.yaml", kThreadsSweep));
  RunOptions options;
  options.check = true;
  std::map<int, std::map<std::string, std::string>> bytes;
  for (int threads : {1, 2}) {
    options.threads = threads;
    options.out_dir = dir_ / ("t" + std::to_string(threads));
    run_scenarios({s}, options);
    bytes[threads] = folder_bytes(options.out_dir);
  }
  EXPECT_EQ(bytes[1], bytes[2]);
  EXPECT_EQ(bytes[2].count("threads/echo/v5/echo.json"), 1u);
  const auto metrics = nlohmann::json::parse(bytes[2].at("threads/metrics.json"));
  const auto& designs = metrics["stages"]["designs"]["metrics"]["variants"];
  ASSERT_EQ(designs.size(), 4u);
  // The same draws for every design: twice the baseline gives a smaller error at 5 m.
  EXPECT_LT(designs["b20_n02"]["d5m"]["optimal_mean_pct"].get<double>(),
            designs["b10_n02"]["d5m"]["optimal_mean_pct"].get<double>());

  // Through the variant cache (filled on 2 threads): the same bytes again.
  options.variant_cache = dir_ / "cache";
  options.out_dir = dir_ / "cached";
  run_scenarios({s}, options);
  EXPECT_EQ(folder_bytes(dir_ / "cached"), bytes[1]);
}

TEST_F(RunnerTest, SweepOnTwoThreadsFailsWithTheErrorOfOneThread) {
  const Scenario s = load_scenario(
      write("fail.yaml",
            "name: fails\nseed: 1\nstages:\n  - name: e\n    type: echo\n    params:\n"
            "      metrics: {a: 1}\n      fail: ''\n    sweep:\n      key: fail\n"
            "      values: ['', 'variant 1 failed', '', 'variant 3 failed', '']\n"));
  for (int threads : {1, 2}) {
    RunOptions options;
    options.threads = threads;
    options.out_dir = dir_ / "out";
    try {
      run_scenarios({s}, options);
      FAIL() << threads;
    } catch (const EstimationError& e) {
      EXPECT_STREQ(e.what(), "variant 1 failed") << threads;
    }
    expect_no_output("fails");
  }
}

TEST_F(RunnerTest, OnlyVariantOutOfRangeIsBadInput) {
  const Scenario s = load_scenario(write("sweep.yaml", kSweep));
  RunOptions task;
  task.out_dir = dir_ / "out";
  task.variant_cache = dir_ / "cache";
  for (int k : {-1, 5}) {
    task.only_variant = k;
    try {
      run_scenarios({s}, task);
      FAIL() << k;
    } catch (const FlagError& e) {
      EXPECT_EQ(e.flag(), "--only-variant");
      EXPECT_NE(std::string(e.what()).find("has 5 swept variants (0 to 4)"), std::string::npos)
          << e.what();
    }
  }
  task.variant_cache.clear();
  task.only_variant = 0;
  EXPECT_THROW(run_scenarios({s}, task), InputError);
}

TEST_F(RunnerTest, VariantCacheOfOtherParamsOrSeedIsBadInput) {
  const Scenario s = load_scenario(write("sweep.yaml", kSweep));
  run_variant_tasks(s, dir_ / "cache", dir_ / "out");
  std::string other_values = kSweep;
  other_values.replace(other_values.find("values: [1, 2, 3]"), 17, "values: [1, 2, 4]");
  std::string other_seed = kSweep;
  other_seed.replace(other_seed.find("seed: 2"), 7, "seed: 3");
  for (const auto& [text, field] : {std::pair{other_values, "params"}, {other_seed, "seed"}}) {
    RunOptions merge;
    merge.out_dir = dir_ / "out";
    merge.variant_cache = dir_ / "cache";
    try {
      run_scenarios({load_scenario(write("other.yaml", text))}, merge);
      FAIL() << field;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), field) << e.what();
      EXPECT_NE(e.file().find("key.json"), std::string::npos) << e.what();
    }
    expect_no_output("sweep");
  }
}

// Issue 22: a variant cache's result.json that is cut short or is not a stage's result is bad
// input naming the file (and the line or key), found before anything is merged.
TEST_F(RunnerTest, AMalformedCachedResultIsBadInputNamingTheFile) {
  const Scenario s = load_scenario(write("sweep.yaml", kSweep));
  run_variant_tasks(s, dir_ / "cache", dir_ / "out");
  const fs::path result = dir_ / "cache/sweep/one/mid/result.json";
  const std::string whole = read_text_file(result);
  for (const auto& [text, line, key, part] :
       {std::tuple{whole.substr(0, whole.size() / 2), -1, "", "not valid JSON"},
        {"{\"metrics\": 5}", 0, "metrics", "not a stage result"},
        {"{\"metrics\": {}, \"files\": [\"../../../x\"]}", 0, "files", "does not exist"},
        {"{\"metrics\": {},\n \"a\": 1e999}", 2, "", "number overflow"}}) {
    SCOPED_TRACE(text);
    write_file_atomic(result, text);
    RunOptions merge;
    merge.out_dir = dir_ / "out";
    merge.variant_cache = dir_ / "cache";
    try {
      run_scenarios({s}, merge);
      FAIL() << "merged";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), result.string()) << e.what();
      EXPECT_EQ(e.key(), key) << e.what();
      if (line >= 0) {
        EXPECT_EQ(e.line(), line) << e.what();
      }
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find("json.exception"), std::string::npos) << e.what();
    }
    expect_no_output("sweep");
  }
}

TEST_F(RunnerTest, CalibrationFromExactProjectionsRecoversTheModelThenMeetsTheNoise) {
  const std::string text =
      "name: c\nseed: 3\nstages:\n  - name: calibration\n    type: calibration_projections\n"
      "    params:\n      sensor:\n        mirror: {a: 0.0281, b: 0.0234, rim_radius: 0.030}\n"
      "        camera: {focal_px: 1350, width: 1024, height: 1024, principal_point: [511.5, "
      "511.5]}\n      noise_px: 0.0\n      board: {cols: 9, rows: 6, square: 0.04}\n"
      "      calibration_views: 6\n      table1_points: 100\n"
      "    sweep: {key: noise_px, values: [0.0, 0.5], labels: [exact, noisy]}\n";
  RunOptions options;
  options.out_dir = dir_ / "out";
  const ScenarioOutcome out = run_scenario(load_scenario(write("c.yaml", text)), options);
  const auto& v = out.metrics["stages"]["calibration"]["metrics"]["variants"];
  EXPECT_LT(v["exact"]["table1"]["mean_px"].get<double>(), 1e-6) << v["exact"].dump();
  EXPECT_EQ(v["exact"]["table1"]["points"], 100);
  // 0.5 px per axis on 54 x 6 corners: the fitted model is far closer than the noise.
  EXPECT_GT(v["noisy"]["table1"]["mean_px"].get<double>(), 0.02) << v["noisy"].dump();
  EXPECT_LT(v["noisy"]["table1"]["mean_px"].get<double>(), 0.35) << v["noisy"].dump();
  EXPECT_NEAR(v["noisy"]["rms_px"].get<double>(), 0.5 * std::sqrt(2.0), 0.1);
}

TEST_F(RunnerTest, SweepOfAKeyTheParamsDoNotHave) {
  expect_load_error(
      "name: s\nseed: 1\nstages:\n  - name: a\n    type: echo\n    params:\n"
      "      metrics: {x: 1}\n    sweep:\n      key: metrics.y\n      values:\n        - 2\n",
      11, "stages[0].sweep.values[0]", "has no key 'metrics.y'");
}

TEST_F(RunnerTest, SweepWithDuplicateLabelsOrBothForms) {
  const std::string head =
      "name: s\nseed: 1\nstages:\n  - name: a\n    type: echo\n    params:\n"
      "      metrics: {x: 1}\n    sweep:\n";
  expect_load_error(head + "      key: metrics.x\n      values: [1, 2]\n      labels: [p, p]\n", 11,
                    "stages[0].sweep.labels[1]", "two variants are labelled 'p'");
  expect_load_error(head +
                        "      key: metrics.x\n      values: [1]\n      variants:\n"
                        "        - {label: p, set: {metrics.x: 2}}\n",
                    12, "stages[0].sweep.variants", "not both");
}

TEST_F(RunnerTest, SweepValueWithAnUnknownKeyFailsAfterTheRun) {
  const Scenario s =
      load_scenario(write("s.yaml",
                          "name: s\nseed: 1\nstages:\n  - name: a\n    type: echo\n    params:\n"
                          "      metrics: {x: 1}\n      fail_not: 1\n    sweep:\n      key: "
                          "metrics.x\n      values: [3]\n"));
  RunOptions options;
  options.out_dir = dir_ / "out";
  try {
    run_scenario(s, options);
    FAIL() << "the unread key fail_not was not reported";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "stages[0].params.fail_not") << e.what();
  }
  expect_no_output("s");
}

TEST_F(RunnerTest, StageSeedsDifferPerStage) {
  EXPECT_NE(stage_seed(1, 0), stage_seed(1, 1));
  EXPECT_NE(stage_seed(1, 0), stage_seed(2, 0));
  EXPECT_EQ(stage_seed(5, 3), stage_seed(5, 3));
}

TEST_F(RunnerTest, CliFailingCheckExitsNonZeroWithJunitFailure) {
  std::string text = kGood;
  text.replace(text.find("max: 2\n"), 7, "max: 1\n");  // a = 1.5 now misses
  const fs::path file = write("fails.yaml", text);
  EXPECT_EQ(run_cli("run " + file.string() + " --out " + (dir_ / "out").string() + " --check"), 4);
  const std::string junit = read_text_file(dir_ / "out/demo/junit.xml");
  EXPECT_NE(junit.find("failures=\"1\""), std::string::npos) << junit;
  EXPECT_NE(junit.find("<failure message=\"numbers.a = 1.5 misses max 1\">a is small</failure>"),
            std::string::npos)
      << junit;
  EXPECT_NE(read_text_file(dir_ / "stderr.txt").find("1 of 2 checks failed"), std::string::npos);
}

TEST_F(RunnerTest, CliMissingMetricFailsTheCheck) {
  std::string text = kGood;
  text.replace(text.find("metric: numbers.a"), 17, "metric: numbers.q");
  const fs::path file = write("missing.yaml", text);
  EXPECT_EQ(run_cli("run " + file.string() + " --out " + (dir_ / "out").string() + " --check"), 4);
  EXPECT_NE(read_text_file(dir_ / "out/demo/junit.xml").find("metric numbers.q is missing"),
            std::string::npos);
}

TEST_F(RunnerTest, CliWithoutCheckIgnoresThresholds) {
  std::string text = kGood;
  text.replace(text.find("max: 2\n"), 7, "max: 1\n");
  const fs::path file = write("fails.yaml", text);
  EXPECT_EQ(run_cli("run " + file.string() + " --out " + (dir_ / "out").string()), 0);
  EXPECT_FALSE(fs::exists(dir_ / "out/demo/junit.xml"));
}

TEST_F(RunnerTest, CliInputErrorExitsNonZeroAndNamesFileLineKey) {
  const fs::path file = write("bad.yaml", "name: demo\nseed: 1\ncolour: red\nstages: []\n");
  EXPECT_EQ(run_cli("run " + file.string() + " --out " + (dir_ / "out").string()), 2);
  EXPECT_NE(read_text_file(dir_ / "stderr.txt").find(file.string() + ":3: colour: unknown key"),
            std::string::npos)
      << read_text_file(dir_ / "stderr.txt");
  expect_no_output("demo");
}

TEST_F(RunnerTest, CliDirectoryRunsEveryScenarioAndPrintsTables) {
  fs::create_directories(dir_ / "scenarios");
  std::string second = kGood;
  second.replace(0, 10, "name: demo2");
  write("scenarios/b.yaml", second);
  write("scenarios/a.yaml", kGood);
  write("scenarios/notes.txt", "not a scenario");
  EXPECT_EQ(run_cli("run " + (dir_ / "scenarios").string() + " --out " + (dir_ / "out").string() +
                    " --check --print"),
            0);
  for (const char* f : {"demo/metrics.json", "demo2/metrics.json", "report.md", "report.html",
                        "junit.xml", "index.html"}) {
    EXPECT_TRUE(fs::exists(dir_ / "out" / f)) << f;
  }
  // The front page is written from the metrics.json files alone.
  std::vector<nlohmann::json> written;
  for (const char* s : {"demo", "demo2"}) {
    written.push_back(nlohmann::json::parse(read_text_file(dir_ / "out" / s / "metrics.json")));
  }
  EXPECT_EQ(read_text_file(dir_ / "out/index.html"), reports::html_index(written, "omni3d report"));
  const std::string combined = read_text_file(dir_ / "out/report.md");
  EXPECT_LT(combined.find("Scenario demo\n"), combined.find("Scenario demo2\n"));
  const std::string printed = read_text_file(dir_ / "stdout.txt");
  EXPECT_NE(printed.find("**Echoed numbers**"), std::string::npos) << printed;
  EXPECT_NE(printed.find("Scenario demo2"), std::string::npos);
  // Not a terminal: no progress lines.
  EXPECT_EQ(read_text_file(dir_ / "stderr.txt"), "");
}

// The CI gate with baselines: a metric that got worse than its stored baseline by more than the
// scenario's tolerance fails even under its absolute threshold.
class BaselineGateTest : public RunnerTest {
 protected:
  // kGood with a relative tolerance of 10 % on every check: a's allowed worsening is 0.15.
  fs::path scenario() {
    std::string text = kGood;
    text.replace(text.find("checks:"), 7, "baseline_tolerance: {relative: 0.1}\nchecks:");
    return write("gated.yaml", text);
  }
  int run_gate(const std::string& extra) {
    return run_cli("run " + scenario().string() + " --out " + (dir_ / "out").string() +
                   " --check --baseline " + (dir_ / "baselines").string() + " " + extra);
  }
  void SetUp() override {
    RunnerTest::SetUp();
    ASSERT_EQ(run_gate("--update-baseline"), 0) << read_text_file(dir_ / "stderr.txt");
    fs::remove_all(dir_ / "out");
  }
};

TEST_F(BaselineGateTest, UpdateWritesEveryCheckValue) {
  const auto baseline = nlohmann::json::parse(read_text_file(dir_ / "baselines/demo.json"));
  EXPECT_EQ(baseline["scenario"], "demo");
  EXPECT_EQ(baseline["values"]["numbers.a"], 1.5);
  EXPECT_EQ(baseline["values"]["numbers.nested.b"], 2.0e-7);
}

TEST_F(BaselineGateTest, WithinTheToleranceOrBetterPasses) {
  EXPECT_EQ(run_gate("--set numbers.metrics.a=1.64"), 0) << read_text_file(dir_ / "stderr.txt");
  fs::remove_all(dir_ / "out");
  EXPECT_EQ(run_gate("--set numbers.metrics.a=0.5"), 0);
  const std::string junit = read_text_file(dir_ / "out/demo/junit.xml");
  EXPECT_NE(junit.find("<property name=\"baseline\" value=\"1.5\"/>"), std::string::npos) << junit;
  EXPECT_NE(junit.find("<property name=\"tolerance\" value=\"0.15\"/>"), std::string::npos);
  EXPECT_NE(junit.find("<property name=\"value\" value=\"0.5\"/>"), std::string::npos);
  EXPECT_NE(junit.find("<property name=\"threshold\" value=\"max 2\"/>"), std::string::npos);
}

TEST_F(BaselineGateTest, WorseThanTheToleranceFailsUnderTheThreshold) {
  EXPECT_EQ(run_gate("--set numbers.metrics.a=1.7"), 4);  // still under max 2
  const std::string junit = read_text_file(dir_ / "out/demo/junit.xml");
  EXPECT_NE(junit.find("failures=\"1\""), std::string::npos) << junit;
  EXPECT_NE(junit.find("numbers.a = 1.7 meets max 2; worse than its baseline 1.5 by 0.2, more "
                       "than the tolerance 0.15 (relative 0.1, absolute 0)"),
            std::string::npos)
      << junit;
  const auto metrics = nlohmann::json::parse(read_text_file(dir_ / "out/demo/metrics.json"));
  EXPECT_EQ(metrics["overrides"][0], "numbers.metrics.a=1.7");
  EXPECT_EQ(metrics["checks"][0]["baseline"], 1.5);
  EXPECT_NE(read_text_file(dir_ / "out/demo/report.md").find("| 1.5 (0.15) | FAIL |"),
            std::string::npos);
}

TEST_F(BaselineGateTest, ForAMinimumWorseIsSmaller) {
  std::string text = kGood;
  text.replace(text.find("max: 2\n"), 7, "min: 1\n    tolerance: {absolute: 0.1}\n");
  const fs::path file = write("min.yaml", text);
  const std::string base = "run " + file.string() + " --out " + (dir_ / "out").string() +
                           " --check --baseline " + (dir_ / "min_baselines").string();
  ASSERT_EQ(run_cli(base + " --update-baseline"), 0);
  fs::remove_all(dir_ / "out");
  EXPECT_EQ(run_cli(base + " --set numbers.metrics.a=3"), 0);  // larger is better here
  fs::remove_all(dir_ / "out");
  EXPECT_EQ(run_cli(base + " --set numbers.metrics.a=1.3"), 4);
}

TEST_F(BaselineGateTest, AMissingBaselineIsBadInputAndNothingRuns) {
  fs::remove(dir_ / "baselines/demo.json");
  EXPECT_EQ(run_gate(""), 2);
  EXPECT_NE(read_text_file(dir_ / "stderr.txt").find("no baseline for scenario 'demo'"),
            std::string::npos)
      << read_text_file(dir_ / "stderr.txt");
  expect_no_output("demo");
}

// Issue 22: a baseline file that is not JSON, holds a number no double can hold, or a value that
// is not a number is bad input naming the file and the line or key; nothing runs.
TEST_F(BaselineGateTest, AMalformedBaselineIsBadInputNamingTheFile) {
  const fs::path file = dir_ / "baselines/demo.json";
  for (const auto& [text, part] :
       {std::pair{"{\"scenario\": \"demo\",\n \"values\": {\"numbers.a\": 1e999}}",
                  ":2: not valid JSON: number overflow parsing '1e999'"},
        {"{\"scenario\": \"demo\", \"values\": {\"numbers.a\": 1.5", ":1: not valid JSON"},
        {"{\"scenario\": \"demo\", \"values\": {\"numbers.a\": \"1.5\"}}",
         ": values.numbers.a: expected a number"},
        {"{\"scenario\": 5, \"values\": {}}", ": scenario: expected 'demo'"},
        {"{\"metrics\": 5}", ": values: expected an object"}}) {
    SCOPED_TRACE(text);
    write_file_atomic(file, text);
    EXPECT_EQ(run_gate(""), 2);
    const std::string err = read_text_file(dir_ / "stderr.txt");
    EXPECT_NE(err.find(file.string() + part), std::string::npos) << err;
    EXPECT_EQ(err.find("json.exception"), std::string::npos) << err;
    expect_no_output("demo");
  }
}

TEST_F(BaselineGateTest, ABadOverrideIsBadInput) {
  EXPECT_EQ(run_gate("--set nostage.x=1"), 2);
  EXPECT_NE(read_text_file(dir_ / "stderr.txt").find("no scenario of this run has a stage named"),
            std::string::npos);
  EXPECT_EQ(run_gate("--set numbers.metrics.zz=1"), 2);
  EXPECT_NE(read_text_file(dir_ / "stderr.txt").find("has no key"), std::string::npos)
      << read_text_file(dir_ / "stderr.txt");
  EXPECT_EQ(run_gate("--set numbers"), 2);
  EXPECT_NE(read_text_file(dir_ / "stderr.txt")
                .find("command line: --set: expected STAGE.KEY=VALUE, got 'numbers'"),
            std::string::npos)
      << read_text_file(dir_ / "stderr.txt");
  expect_no_output("demo");
}

TEST_F(RunnerTest, BaselineNeedsCheck) {
  const fs::path file = write("good.yaml", kGood);
  EXPECT_EQ(run_cli("run " + file.string() + " --out " + (dir_ / "out").string() + " --baseline " +
                    (dir_ / "b").string()),
            2);
}

TEST_F(RunnerTest, ToleranceNeedsAKey) {
  std::string text = kGood;
  text.replace(text.find("    why: \"a is small\"\n"), 21, "    tolerance: {}\n");
  expect_load_error(text, 12, "checks[0].tolerance", "relative, absolute or both");
}

TEST_F(RunnerTest, SweepProductRunsEveryCombinationAndListsTheTargetsMet) {
  const Scenario s = load_scenario(write(
      "p.yaml",
      "name: p\nseed: 1\nstages:\n  - name: a\n    type: echo\n    params:\n"
      "      metrics: {x: 1, y: 2}\n    sweep:\n      product:\n"
      "        - {key: metrics.x, values: [1, 3], labels: [x1, x3]}\n"
      "        - {variants: [{label: y5, set: {metrics.y: 5}}, {label: y7, set: {metrics.y: 7}}]}\n"
      "      table: [x, y]\n      target: {metric: y, max: 6, name: small y}\n"));
  ASSERT_EQ(s.stages[0].sweep->variants.size(), 4u);
  EXPECT_EQ(s.stages[0].sweep->variants[1].label, "x1_y7");
  RunOptions options;
  options.out_dir = dir_ / "out";
  const ScenarioOutcome out = run_scenario(s, options);
  const auto& metrics = out.metrics["stages"]["a"]["metrics"];
  EXPECT_EQ(metrics["variants"]["x3_y7"]["x"], 3.0);
  EXPECT_EQ(metrics["variants"]["x3_y7"]["y"], 7.0);
  EXPECT_EQ(metrics["meeting_target"], 2);
  EXPECT_EQ(metrics["target_met"]["x3_y5"], 1);
  EXPECT_EQ(metrics["target_met"]["x3_y7"], 0);
  const auto& target = out.metrics["stages"]["a"]["tables"][1];
  EXPECT_EQ(target["title"], "Designs that meet the target: small y");
  EXPECT_EQ(target["rows"].size(), 2u);
  EXPECT_EQ(out.metrics["stages"]["a"]["figures"][0]["name"], "sweep");
}

TEST_F(RunnerTest, SweepProductFactorsMustNotSetTheSameKey) {
  expect_load_error(
      "name: p\nseed: 1\nstages:\n  - name: a\n    type: echo\n    params:\n"
      "      metrics: {x: 1}\n    sweep:\n      product:\n"
      "        - {key: metrics.x, values: [1]}\n        - {key: metrics.x, values: [2]}\n",
      11, "stages[0].sweep.product[1].values[0]", "two factors of the product set 'metrics.x'");
}

}  // namespace
}  // namespace omni3d
