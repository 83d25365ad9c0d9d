#include "omni3d/runner/run.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <iostream>
#include <set>
#include <sstream>
#include <utility>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/json_file.h"
#include "omni3d/io/limits.h"
#include "omni3d/io/output_path.h"
#include "omni3d/io/parallel.h"
#include "omni3d/reports/figures.h"
#include "omni3d/reports/format.h"
#include "omni3d/reports/report.h"
#include "omni3d/runner/baseline.h"
#include "omni3d/runner/stage.h"
#include "omni3d/sim/render_cache.h"
#include "software.h"
#include "variant_cache.h"

namespace omni3d {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The scenario file as recorded in metrics.json: relative to the repository when inside it, so
// that the bytes do not depend on where the repository was cloned.
std::string recorded_file_name(const fs::path& file, const fs::path& repo_dir) {
  std::error_code ec;
  const fs::path canonical_file = fs::weakly_canonical(file, ec);
  const fs::path canonical_repo = fs::weakly_canonical(repo_dir, ec);
  if (!ec) {
    const fs::path relative = canonical_file.lexically_relative(canonical_repo);
    if (!relative.empty() && *relative.begin() != "..") return relative.generic_string();
  }
  return file.generic_string();
}

// What is wrong with a stage's result, as {key, problem}; an empty problem when nothing. It must be
// an object with "metrics" (object), optional "tables" (array), "figures" (array of objects with
// a "name" and maybe a "data" file) and "files" (array of names that exist in its folder).
std::pair<std::string, std::string> stage_result_problem(const json& result,
                                                         const fs::path& stage_dir) {
  if (!result.is_object()) return {"", "not a JSON object"};
  if (!result.contains("metrics") || !result["metrics"].is_object()) {
    return {"metrics", "no \"metrics\" object"};
  }
  if (result.contains("tables") && !result["tables"].is_array()) {
    return {"tables", "\"tables\" is not a list"};
  }
  if (result.contains("figures") && !result["figures"].is_array()) {
    return {"figures", "\"figures\" is not a list"};
  }
  for (const json& f : result.value("figures", json::array())) {
    if (!f.is_object() || !f.contains("name") || !f["name"].is_string()) {
      return {"figures", "a figure without a name: " + f.dump()};
    }
    if (f.contains("data") &&
        (!f["data"].is_string() || !fs::exists(stage_dir / f["data"].get<std::string>()))) {
      return {"figures", "figure data " + f["data"].dump() + " does not exist"};
    }
  }
  if (!result.contains("files")) return {};
  if (!result["files"].is_array()) return {"files", "\"files\" is not a list"};
  for (const json& f : result["files"]) {
    if (!f.is_string() || !fs::exists(stage_dir / f.get<std::string>())) {
      return {"files", "listed file " + f.dump() + " does not exist"};
    }
  }
  return {};
}

// A violation by a stage that just ran is a bug of the stage.
void validate_stage_result(const std::string& stage_name, const json& result,
                           const fs::path& stage_dir) {
  const auto [key, problem] = stage_result_problem(result, stage_dir);
  if (!problem.empty()) {
    throw std::logic_error("stage '" + stage_name + "' returned a malformed result: " + problem);
  }
}

// One write per line: the variants of a sweep report from several threads.
void progress(const RunOptions& options, const std::string& line) {
  if (options.progress) std::cerr << line + "\n" << std::flush;
}

// Runs one stage (or one variant of a swept stage) into ctx.out_dir and checks its result.
json run_one(const std::string& label, const std::string& type, const ConfigNode& params,
             StageContext& ctx) {
  fs::create_directories(ctx.out_dir);
  json result = stage_registry().at(type)(params, ctx);
  params.check_all_used();  // after the run: the stage reads its keys as it needs them
  validate_stage_result(label, result, ctx.out_dir);
  result["params"] = params.to_json();
  return result;
}

// The value at a dotted key of a stage's metrics, or null.
json metric_at(const json& metrics, const std::string& dotted_key) {
  const json* node = &metrics;
  std::stringstream parts(dotted_key);
  std::string part;
  while (std::getline(parts, part, '.')) {
    if (!node->is_object() || !node->contains(part)) return nullptr;
    node = &(*node)[part];
  }
  return *node;
}

// What a variant sets `key` to, for the sweep's table: the scalar's text, "(list)"/"(map)", or
// null when this variant does not set it.
json set_value_cell(const SweepVariant& v, const std::string& key) {
  for (const auto& [k, value] : v.set) {
    if (k != key) continue;
    if (value.is_scalar()) return value.as_string();
    return value.is_sequence() ? "(list)" : "(map)";
  }
  return nullptr;
}

// The sweep's figure: each table metric (from column first_metric_column on) that some variant
// gives as a number, against the variant, a panel each.
json sweep_figures(const StageSpec& spec, const json& rows, size_t first_metric_column) {
  json panels = json::array();
  for (size_t m = 0; m < spec.sweep->table_metrics.size(); ++m) {
    const size_t column = first_metric_column + m;
    if (std::none_of(rows.begin(), rows.end(),
                     [&](const json& row) { return row[column].is_number(); })) {
      continue;
    }
    panels.push_back({{"kind", "table"},
                      {"table", 0},
                      {"x", 0},
                      {"y", {column}},
                      {"ylabel", spec.sweep->table_metrics[m]}});
  }
  if (panels.empty()) return json::array();
  return json::array({{{"name", "sweep"},
                       {"title", "Sweep of " + spec.name},
                       {"caption", "A point per variant (labels as in the table above)."},
                       {"panels", panels}}});
}

// The variants that meet the sweep's target, as a table and as metrics "meeting_target" (their
// count) and "target_met.<label>" (1 or 0).
json target_table(const SweepTarget& target, const json& variants, json* metrics) {
  json rows = json::array(), met = json::object();
  int count = 0;
  for (auto it = variants.begin(); it != variants.end(); ++it) {
    const json value = metric_at(it.value(), target.metric);
    const bool meets = value.is_number() && target.met_by(value.get<double>());
    met[it.key()] = meets ? 1 : 0;
    if (meets) ++count, rows.push_back({it.key(), value});
  }
  (*metrics)["meeting_target"] = count;
  (*metrics)["target_met"] = met;
  std::string bound;
  if (target.min) bound += ">= " + reports::format_number(*target.min);
  if (target.max)
    bound += (bound.empty() ? "<= " : " and <= ") + reports::format_number(*target.max);
  return {{"title", "Designs that meet the target: " + target.name},
          {"columns", {"variant", target.metric}},
          {"rows", rows},
          {"note", std::to_string(count) + " of " + std::to_string(variants.size()) +
                       " variants have " + target.metric + " " + bound + "."}};
}

// One variant of a swept stage into `dest`: run there or, with options.variant_cache, taken from
// the cache (run and stored first when missing). An empty `dest` only fills the cache.
json run_variant(const StageSpec& spec, const SweepVariant& v, StageContext& ctx,
                 const RunOptions& options, const fs::path& dest) {
  const std::string label = spec.name + "/" + v.label;
  auto run_into = [&](const fs::path& folder) {
    ctx.out_dir = folder;
    json result = run_one(label, spec.type, v.params, ctx);
    for (const auto& [key, value] : v.set) value.check_all_used();
    return result;
  };
  if (options.variant_cache.empty()) return run_into(dest);
  const VariantCache cache(options.variant_cache);
  const json key = VariantCache::key(ctx.scenario_name, spec, v, ctx.seed);
  if (!cache.has(ctx.scenario_name, spec.name, v.label, key)) {
    VariantCache::Entry entry = cache.begin_entry(ctx.scenario_name, spec.name, v.label);
    entry.commit(key, run_into(entry.output_dir()));
  }
  if (dest.empty()) return json();
  return cache.restore(ctx.scenario_name, spec.name, v.label, dest);
}

// Every variant of a swept stage, into ctx.out_dir/<label>, on up to options.threads workers at
// once, each stage run with its share of the threads; the results in variant order. A variant
// shares nothing with another but its read-only inputs (params, earlier stages), so the results,
// and the error when one fails (for_each_index_in_parallel), are those of a run on one thread.
std::vector<json> run_variants(const StageSpec& spec, const StageContext& ctx,
                               const RunOptions& options) {
  const std::vector<SweepVariant>& variants = spec.sweep->variants;
  const int threads = resolved_thread_count(options.threads);
  const int workers = static_cast<int>(std::min(static_cast<size_t>(threads), variants.size()));
  StageContext shared = ctx;
  if (workers > 1) shared.threads = threads / workers;
  fs::create_directories(ctx.out_dir);  // before the variants create their folders in it
  std::vector<json> results(variants.size());
  for_each_index_in_parallel(variants.size(), workers, [&](size_t k) {
    StageContext variant_ctx = shared;  // run_variant sets its out_dir
    progress(options, "  " + spec.name + " variant " + variants[k].label);
    results[k] =
        run_variant(spec, variants[k], variant_ctx, options, ctx.out_dir / variants[k].label);
  });
  return results;
}

// A swept stage: every variant in its own folder with the same seed; metrics by label, and one
// table with a row per variant (the values it sets, then the chosen metrics).
json run_sweep(const StageSpec& spec, const StageContext& ctx, const RunOptions& options) {
  json variants = json::object(), files = json::array(), rows = json::array();
  json variant_params = json::object();  // each variant's params, for a later design_answer
  std::vector<std::string> set_keys;     // every key some variant sets, in order of appearance
  for (const SweepVariant& v : spec.sweep->variants) {
    for (const auto& [key, unused] : v.set) {
      if (std::find(set_keys.begin(), set_keys.end(), key) == set_keys.end()) {
        set_keys.push_back(key);
      }
    }
  }
  json columns = json::array({"variant"});
  for (const std::string& key : set_keys) columns.push_back(key);
  for (const std::string& metric : spec.sweep->table_metrics) columns.push_back(metric);
  const std::vector<json> results = run_variants(spec, ctx, options);
  for (size_t k = 0; k < results.size(); ++k) {
    const SweepVariant& v = spec.sweep->variants[k];
    const json& result = results[k];
    for (const json& f : result.value("files", json::array())) {
      files.push_back(v.label + "/" + f.get<std::string>());
    }
    json row = json::array({v.label});
    for (const std::string& key : set_keys) row.push_back(set_value_cell(v, key));
    for (const std::string& metric : spec.sweep->table_metrics) {
      row.push_back(metric_at(result["metrics"], metric));
    }
    rows.push_back(row);
    variants[v.label] = result["metrics"];
    variant_params[v.label] = result["params"];
  }
  json table = {{"title", "Sweep of " + spec.name + " (" + spec.type + ")"},
                {"columns", columns},
                {"rows", rows},
                {"note",
                 "One run of the stage per variant, all with the same seed. Every "
                 "metric of every variant is in metrics.json as " +
                     spec.name + ".variants.<label>.<key>; output in " + spec.name + "/<label>/."}};
  json metrics = {{"variants", variants}};
  json tables = json::array({table});  // not {table}: clang reads that as a copy of table
  if (spec.sweep->target) tables.push_back(target_table(*spec.sweep->target, variants, &metrics));
  return {{"metrics", metrics},
          {"tables", tables},
          {"files", files},
          {"figures", sweep_figures(spec, rows, 1 + set_keys.size())},
          {"params", spec.params.to_json()},
          {"variant_params", variant_params}};
}

// The check pass of one stage (or sweep variant): runs it up to ctx.params_read(), then reports
// its first unknown key. Nothing is written.
void check_stage_params(const std::string& label, const std::string& type, const ConfigNode& params,
                        StageContext ctx) {
  ctx.check_only = true;
  try {
    stage_registry().at(type)(params, ctx);
  } catch (const StageContext::ParamsChecked&) {
    params.check_all_used();
    return;
  }
  throw std::logic_error("stage '" + label + "' (" + type + ") never calls ctx.params_read()");
}

// Every stage of every scenario, before any runs: bad parameters are errors at once.
void check_all_stage_params(const std::vector<Scenario>& scenarios, const RunOptions& options) {
  for (const Scenario& scenario : scenarios) {
    for (size_t i = 0; i < scenario.stages.size(); ++i) {
      const StageSpec& spec = scenario.stages[i];
      StageContext ctx;
      ctx.scenario_name = scenario.name;
      ctx.scenario_file = scenario.file;
      ctx.repo_dir = options.repo_dir;
      ctx.out_dir = options.out_dir / scenario.name / spec.name;
      ctx.scenario_out_dir = options.out_dir / scenario.name;
      ctx.seed = stage_seed(scenario.seed, i);
      ctx.threads = options.threads;
      if (!spec.sweep) {
        check_stage_params(spec.name, spec.type, spec.params, ctx);
        continue;
      }
      for (const SweepVariant& v : spec.sweep->variants) {
        check_stage_params(spec.name + "/" + v.label, spec.type, v.params, ctx);
        for (const auto& [key, value] : v.set) value.check_all_used();
      }
    }
  }
}

// Every stage in order into `staging`. With `only` (--only-variant), the stages up to its stage
// but no other swept one, and of its stage only that variant, into the cache.
json run_stages(const Scenario& scenario, const RunOptions& options, const fs::path& staging,
                sim::RenderCache* cache, const VariantRef* only = nullptr) {
  json stages = json::object();
  json order = json::array();
  for (size_t i = 0; i < scenario.stages.size(); ++i) {
    const StageSpec& spec = scenario.stages[i];
    if (only && (i > only->stage_index || (spec.sweep && i != only->stage_index))) continue;
    progress(options, "[" + scenario.name + " " + std::to_string(i + 1) + "/" +
                          std::to_string(scenario.stages.size()) + "] " + spec.name + " (" +
                          spec.type + ")");
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    StageContext ctx;
    ctx.scenario_name = scenario.name;
    ctx.scenario_file = scenario.file;
    ctx.repo_dir = options.repo_dir;
    ctx.out_dir = staging / spec.name;
    ctx.scenario_out_dir = staging;
    ctx.seed = stage_seed(scenario.seed, i);
    ctx.threads = options.threads;
    ctx.earlier_stages = &stages;
    ctx.render_cache = cache;
    if (only && i == only->stage_index) {
      progress(options, "  " + spec.name + " variant " + only->label + " (only)");
      run_variant(spec, spec.sweep->variants[only->variant_index], ctx, options, fs::path());
      break;
    }
    json result = spec.sweep ? run_sweep(spec, ctx, options)
                             : run_one(spec.name, spec.type, spec.params, ctx);
    result["type"] = spec.type;
    stages[spec.name] = std::move(result);
    order.push_back(spec.name);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    progress(options, "[" + scenario.name + "] " + spec.name + " done in " +
                          reports::format_number(seconds) + " s (CPU " +
                          reports::format_number(cpu_seconds) + " s, all threads)");
  }
  return json{{"stages", stages}, {"stage_order", order}};
}

// --only-variant: one variant of the one scenario into the cache; the earlier stages write into a
// scratch folder that is removed.
void run_variant_task(const std::vector<Scenario>& scenarios, const RunOptions& options) {
  if (scenarios.size() != 1 || options.variant_cache.empty()) {
    throw FlagError("--only-variant", "needs --variant-cache DIR and exactly one scenario");
  }
  const Scenario& scenario = scenarios[0];
  const std::vector<VariantRef> variants = list_variants(scenario);
  const int k = *options.only_variant;
  if (k < 0 || k >= static_cast<int>(variants.size())) {
    throw FlagError("--only-variant",
                    std::to_string(k) + " is out of range: " + scenario.name + " has " +
                        std::to_string(variants.size()) + " swept variants (0 to " +
                        std::to_string(static_cast<int>(variants.size()) - 1) + ")");
  }
  check_all_stage_params(scenarios, options);
  const fs::path scenario_cache = options.variant_cache / scenario.name;
  std::error_code ec;
  fs::create_directories(scenario_cache, ec);  // tasks racing to create it is fine
  StagingDir scratch(scenario_cache / ("scratch-" + std::to_string(k)), "--variant-cache");
  run_stages(scenario, options, scratch.path(), nullptr, &variants[k]);
}

}  // namespace

std::vector<VariantRef> list_variants(const Scenario& scenario) {
  std::vector<VariantRef> out;
  for (size_t i = 0; i < scenario.stages.size(); ++i) {
    const StageSpec& spec = scenario.stages[i];
    if (!spec.sweep) continue;
    for (size_t v = 0; v < spec.sweep->variants.size(); ++v) {
      out.push_back({i, v, spec.name, spec.sweep->variants[v].label});
    }
  }
  return out;
}

std::uint64_t stage_seed(std::uint64_t scenario_seed, size_t stage_index) {
  std::uint64_t z = scenario_seed + 0x9E3779B97F4A7C15ULL * (stage_index + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::string RunSummary::brief() const {
  std::string out =
      std::to_string(scenarios.size()) + " scenario" + (scenarios.size() == 1 ? "" : "s");
  if (checks_run > 0) {
    out +=
        ", " + std::to_string(checks_run) + " checks, " + std::to_string(checks_failed) + " failed";
  }
  return out;
}

namespace {

// run_scenario after the check pass.
ScenarioOutcome run_checked_scenario(const Scenario& scenario, const RunOptions& options,
                                     sim::RenderCache* cache) {
  ScenarioOutcome outcome;
  outcome.name = scenario.name;
  outcome.out_dir = options.out_dir / scenario.name;
  // A missing baseline is bad input: found before anything runs.
  const bool compare = options.check && !options.baseline_dir.empty() && !options.update_baseline;
  const json baseline = compare ? load_baseline(options.baseline_dir, scenario.name) : json();
  StagingDir staging(outcome.out_dir);

  json metrics = run_stages(scenario, options, staging.path(), cache);
  metrics["scenario"] = scenario.name;
  metrics["description"] = scenario.description;
  metrics["file"] = recorded_file_name(scenario.file, options.repo_dir);
  metrics["seed"] = scenario.seed;
  metrics["software"] = software_versions();
  if (!scenario.overrides.empty()) metrics["overrides"] = scenario.overrides;
  if (options.check) {
    metrics["checks"] = evaluate_checks(scenario.checks, metrics, compare ? &baseline : nullptr);
    for (const json& c : metrics["checks"]) {
      ++outcome.checks_run;
      if (!c["passed"].get<bool>()) ++outcome.checks_failed;
    }
  }
  // The report sees only what metrics.json holds.
  outcome.metrics = reports::write_report_folder(staging.path(), metrics);
  if (options.check) {
    write_file_atomic(staging.path() / "junit.xml", junit_xml({outcome.metrics}));
  }
  staging.commit();
  if (options.check && options.update_baseline)
    write_baseline(options.baseline_dir, outcome.metrics);
  return outcome;
}

}  // namespace

json load_stage_result(const fs::path& file, const fs::path& stage_dir) {
  const json result = read_json_file(file);
  const auto [key, problem] = stage_result_problem(result, stage_dir);
  if (!problem.empty()) throw InputError(file.string(), 0, key, "not a stage result: " + problem);
  return result;
}

ScenarioOutcome run_scenario(const Scenario& scenario, const RunOptions& options) {
  resolved_thread_count(options.threads);
  check_all_stage_params({scenario}, options);
  return run_checked_scenario(scenario, options, nullptr);
}

RunSummary run_scenarios(const std::vector<Scenario>& scenarios, const RunOptions& options) {
  std::set<std::string> names;
  for (const Scenario& s : scenarios) {
    if (!names.insert(s.name).second) {
      throw InputError(s.file.string(), 0, "name",
                       "another scenario of this run is also named '" + s.name + "'");
    }
  }
  resolved_thread_count(options.threads);
  if (options.only_variant) {
    run_variant_task(scenarios, options);
    return {};
  }
  check_all_stage_params(scenarios, options);
  if (options.check && !options.baseline_dir.empty() && !options.update_baseline) {
    for (const Scenario& s : scenarios) load_baseline(options.baseline_dir, s.name);
  }
  // Every output folder is checked before any scenario runs.
  check_output_root(options.out_dir, "--out");
  for (const Scenario& s : scenarios) check_output_folder(options.out_dir / s.name, "--out");
  prepare_output_root(options.out_dir, "--out");
  RunSummary summary;
  std::vector<json> all_metrics;
  sim::RenderCache cache(options.render_cache_bytes);
  sim::RenderCache* shared = options.render_cache_bytes > 0 ? &cache : nullptr;
  for (const Scenario& s : scenarios) {
    summary.scenarios.push_back(run_checked_scenario(s, options, shared));
    summary.checks_run += summary.scenarios.back().checks_run;
    summary.checks_failed += summary.scenarios.back().checks_failed;
    all_metrics.push_back(summary.scenarios.back().metrics);
  }
  if (cache.hits() > 0) {
    progress(options, "render cache: " + std::to_string(cache.hits()) + " of " +
                          std::to_string(cache.hits() + cache.misses()) +
                          " views were traced before");
  }
  if (scenarios.size() > 1) {
    const std::string title = "omni3d report";
    write_file_atomic(options.out_dir / "report.md",
                      reports::markdown_combined(all_metrics, title));
    write_file_atomic(options.out_dir / "report.html", reports::html_combined(all_metrics, title));
    write_file_atomic(options.out_dir / "index.html", reports::html_index(all_metrics, title));
    if (options.check) write_file_atomic(options.out_dir / "junit.xml", junit_xml(all_metrics));
  }
  return summary;
}

}  // namespace omni3d
