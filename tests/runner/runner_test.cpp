// The scenario runner: schema errors name file:line:key, checks fail loudly, nothing partial is
// left behind, and the same scenario gives the same bytes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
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
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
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
  for (const char* f :
       {"demo/metrics.json", "demo2/metrics.json", "report.md", "report.html", "junit.xml"}) {
    EXPECT_TRUE(fs::exists(dir_ / "out" / f)) << f;
  }
  const std::string combined = read_text_file(dir_ / "out/report.md");
  EXPECT_LT(combined.find("Scenario demo\n"), combined.find("Scenario demo2\n"));
  const std::string printed = read_text_file(dir_ / "stdout.txt");
  EXPECT_NE(printed.find("**Echoed numbers**"), std::string::npos) << printed;
  EXPECT_NE(printed.find("Scenario demo2"), std::string::npos);
  // Not a terminal: no progress lines.
  EXPECT_EQ(read_text_file(dir_ / "stderr.txt"), "");
}

}  // namespace
}  // namespace omni3d
