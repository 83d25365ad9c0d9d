#include "omni3d/pipelines/eval_report.h"

#include <Eigen/Geometry>
#include <sstream>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/output_path.h"
#include "omni3d/pipelines/trajectory_files.h"
#include "omni3d/reports/figures.h"
#include "omni3d/reports/format.h"
#include "omni3d/reports/report.h"

namespace omni3d::pipelines {
namespace {

using nlohmann::json;
using reports::format_number;

json statistics_json(const eval::ErrorStatistics& s) {
  return {{"count", s.count}, {"rmse", s.rmse}, {"mean", s.mean}, {"median", s.median},
          {"std", s.std_dev}, {"min", s.min},   {"max", s.max},   {"sse", s.sse}};
}

json statistics_row(const std::string& what, const eval::ErrorStatistics& s) {
  return {what, s.rmse, s.mean, s.median, s.std_dev, s.min, s.max, s.count};
}

json drift_json(const eval::Evaluation& e) {
  if (!e.drift) return nullptr;
  return {{"path_length_m", e.drift->path_length_m},
          {"final_error_m", e.drift->final_error_m},
          {"final_pct", e.drift->final_pct},
          {"mean_pct", e.drift->mean_pct},
          {"max_error_m", e.drift->max_error_m}};
}

json alignment_json(const eval::Alignment& a) {
  const Eigen::Vector3d& t = a.reference_from_estimate.translation;
  return {{"kind", eval::to_string(a.kind)},
          {"scale", a.scale},
          {"rotation_deg",
           Eigen::AngleAxisd(a.reference_from_estimate.rotation).angle() * 180.0 / M_PI},
          {"translation_m", {t.x(), t.y(), t.z()}}};
}

std::string rpe_name(const eval::Evaluation& e) {
  return "RPE over " + format_number(e.rpe.delta) + " " + eval::to_string(e.rpe.unit);
}

json tables(const eval::Evaluation& e, const json& params) {
  const json rows = {statistics_row("APE translation (m)", e.ape_translation),
                     statistics_row("APE rotation (deg)", e.ape_rotation),
                     statistics_row(rpe_name(e) + ": translation (m)", e.rpe.translation),
                     statistics_row(rpe_name(e) + ": rotation (deg)", e.rpe.rotation)};
  std::ostringstream note;
  note << e.pairs.size() << " estimated poses have a reference pose within "
       << format_number(params.at("max_time_difference_s").get<double>())
       << " s (the nearest). APE after " << eval::to_string(e.ape.alignment.kind)
       << " alignment (scale " << format_number(e.ape.alignment.scale)
       << "); RPE: every start pose, as evo_rpe --all_pairs, on the aligned estimate.";
  json out = json::array({{{"title", "Absolute and relative pose errors"},
                           {"columns", {"", "rmse", "mean", "median", "std", "min", "max", "n"}},
                           {"rows", rows},
                           {"note", note.str()}}});
  if (e.drift) {
    out.push_back({{"title", "Drift"},
                   {"columns", {"path (m)", "final error (m)", "final (% of path)", "mean (%)"}},
                   {"rows",
                    {{e.drift->path_length_m, e.drift->final_error_m, e.drift->final_pct,
                      e.drift->mean_pct}}},
                   {"note",
                    "The first estimated pose put on the reference's; mean: the error "
                    "over the distance travelled at every pose past 10 % of the path."}});
  }
  return out;
}

json xy(const std::string& label, const std::vector<double>& x, const std::vector<double>& y,
        const std::string& colour) {
  return {{"label", label}, {"x", x}, {"y", y}, {"color", colour}};
}

json top_view(const eval::Trajectory& reference, const eval::Evaluation& e) {
  std::vector<double> rx, ry, ex, ey;
  for (const eval::TimedPose& p : reference) {
    rx.push_back(p.world_from_body.translation.x());
    ry.push_back(p.world_from_body.translation.y());
  }
  for (const Rigid3d& p : e.aligned)
    ex.push_back(p.translation.x()), ey.push_back(p.translation.y());
  return {
      {"kind", "xy"},
      {"series", {xy("reference", rx, ry, "#000000"), xy("estimate (aligned)", ex, ey, "#d62728")}},
      {"xlabel", "x (m)"},
      {"ylabel", "y (m)"},
      {"equal", true},
      {"title", "top view"}};
}

json panel(const std::string& title, const std::string& xlabel, const std::string& ylabel,
           const json& series) {
  return {
      {"kind", "xy"}, {"series", series}, {"xlabel", xlabel}, {"ylabel", ylabel}, {"title", title}};
}

json figure(const std::filesystem::path& stage_dir, const std::string& name,
            const std::string& title, const std::string& caption, const json& panels) {
  const std::string data = "fig_" + name + ".json";
  write_json_atomic(stage_dir / data, {{"panels", panels}});
  return {{"name", name}, {"title", title}, {"caption", caption}, {"data", data}};
}

}  // namespace

json eval_metrics(const eval::Evaluation& e, const json& params) {
  return {{"poses",
           {{"associated", e.pairs.size()},
            {"reference", params.at("reference_poses")},
            {"estimate", params.at("estimate_poses")}}},
          {"alignment", alignment_json(e.ape.alignment)},
          {"ape",
           {{"translation_m", statistics_json(e.ape_translation)},
            {"rotation_deg", statistics_json(e.ape_rotation)}}},
          {"rpe",
           {{"delta", e.rpe.delta},
            {"delta_unit", eval::to_string(e.rpe.unit)},
            {"translation_m", statistics_json(e.rpe.translation)},
            {"rotation_deg", statistics_json(e.rpe.rotation)}}},
          {"drift", drift_json(e)}};
}

json eval_document(const json& params, const eval::Evaluation& e) {
  json stage = {{"type", "trajectory_eval"},
                {"params", params},
                {"metrics", eval_metrics(e, params)},
                {"tables", tables(e, params)},
                {"files", json::array()}};
  const std::string estimate = params.at("estimate").get<std::string>();
  return {{"scenario", "eval"},
          {"description",
           "omni3d eval: " + estimate + " against " + params.at("reference").get<std::string>()},
          {"file", estimate},
          {"stage_order", json::array({kEvalStage})},
          {"stages", {{kEvalStage, stage}}}};
}

json eval_figures(const std::filesystem::path& stage_dir, const eval::Trajectory& reference,
                  const eval::Evaluation& e) {
  std::vector<double> start_t;
  for (int i : e.rpe.first) start_t.push_back(e.pairs.t[i]);
  const std::string red = "#d62728", blue = "#1f77b4";
  const std::string aligned = eval::to_string(e.ape.alignment.kind);
  const json along_path =
      panel("APE along the path", "distance travelled (m)", "position error (m)",
            json::array({xy("APE translation", e.distance_m, e.ape.errors_m, red)}));
  const json ape_t = panel("APE along time", "time (s)", "position error (m)",
                           json::array({xy("APE translation", e.pairs.t, e.ape.errors_m, red)}));
  const json rpe_t =
      panel(rpe_name(e) + " along time", "time of the first pose (s)", "translation error (m)",
            json::array({xy("RPE translation", start_t, e.rpe.translation_m, blue)}));
  const json ape_r =
      panel("APE rotation along time", "time (s)", "rotation error (deg)",
            json::array({xy("APE rotation", e.pairs.t, e.ape.rotation_errors_deg, red)}));
  const json rpe_r =
      panel(rpe_name(e) + ": rotation", "time of the first pose (s)", "rotation error (deg)",
            json::array({xy("RPE rotation", start_t, e.rpe.rotation_deg, blue)}));
  return {figure(stage_dir, "trajectories", "Reference and estimate from above",
                 "The estimate after " + aligned +
                     " alignment over the reference (x, y), and its position error along the "
                     "reference's path.",
                 {top_view(reference, e), along_path}),
          figure(stage_dir, "translation_errors", "Translation errors along time",
                 "Absolute position error after " + aligned +
                     " alignment, and the relative "
                     "translation error of each pair of poses " +
                     format_number(e.rpe.delta) + " " + eval::to_string(e.rpe.unit) +
                     " apart, at the time of its first pose.",
                 {ape_t, rpe_t}),
          figure(stage_dir, "rotation_errors", "Rotation errors along time",
                 "Angle of R_ref^T R_est after the alignment (APE) and of the relative rotation "
                 "error (RPE), degrees.",
                 {ape_r, rpe_r})};
}

std::string eval_summary(const eval::Evaluation& e) {
  std::ostringstream out;
  auto line = [&](const std::string& what, const eval::ErrorStatistics& s) {
    out << what << ": rmse " << format_number(s.rmse) << "  mean " << format_number(s.mean)
        << "  median " << format_number(s.median) << "  std " << format_number(s.std_dev)
        << "  min " << format_number(s.min) << "  max " << format_number(s.max) << "  (" << s.count
        << ")\n";
  };
  out << "eval: " << e.pairs.size() << " associated poses, "
      << eval::to_string(e.ape.alignment.kind) << " alignment (scale "
      << format_number(e.ape.alignment.scale) << ")\n";
  line("APE translation (m)", e.ape_translation);
  line("APE rotation (deg)", e.ape_rotation);
  line(rpe_name(e) + ": translation (m)", e.rpe.translation);
  line(rpe_name(e) + ": rotation (deg)", e.rpe.rotation);
  if (e.drift) {
    out << "drift: " << format_number(e.drift->final_pct) << " % of "
        << format_number(e.drift->path_length_m) << " m (final error "
        << format_number(e.drift->final_error_m) << " m), mean " << format_number(e.drift->mean_pct)
        << " %\n";
  }
  return out.str();
}

namespace {

json params_of(const EvalCommandOptions& o, const eval::Trajectory& truth,
               const eval::Trajectory& estimate) {
  return {{"reference", o.truth},
          {"estimate", o.estimate},
          {"reference_format", o.truth_format},
          {"estimate_format", o.estimate_format},
          {"reference_poses", truth.size()},
          {"estimate_poses", estimate.size()},
          {"align", o.align},
          {"delta", o.delta},
          {"delta_unit", o.delta_unit},
          {"max_time_difference_s", o.max_time_difference_s}};
}

}  // namespace

void run_eval_command(const EvalCommandOptions& o, std::ostream& log) {
  const eval::Trajectory truth =
      read_trajectory_file(o.truth, trajectory_format_from_string(o.truth_format));
  const eval::Trajectory estimate =
      read_trajectory_file(o.estimate, trajectory_format_from_string(o.estimate_format));
  const eval::Evaluation e = eval::evaluate(truth, estimate, o.evaluation);

  StagingDir out(o.out);  // the folder appears, or is replaced, only when complete
  json doc = eval_document(params_of(o, truth, estimate), e);
  if (o.plot) {
    const std::filesystem::path stage_dir = out.path() / kEvalStage;
    std::filesystem::create_directories(stage_dir);
    doc["stages"][kEvalStage]["figures"] = eval_figures(stage_dir, truth, e);
  }
  write_json_atomic(out.path() / "metrics.json", doc);
  reports::draw_figures(out.path(), doc);
  write_file_atomic(out.path() / "report.md", reports::markdown_report(doc));
  write_file_atomic(out.path() / "report.html", reports::html_report(doc));
  out.commit();
  log << eval_summary(e);
}

}  // namespace omni3d::pipelines
