// Stage "design_answer": the design study's answer to a target. The designs are the variants of
// an earlier swept stage; each target figure is a metric of that stage or of another swept stage
// (a variant matched by label: the one whose label parts are all parts of the design's label,
// e.g. calibration's paper1k_n02 for the design b10cm_paper1k_n02). The answer: the designs
// that meet every figure, and the Pareto front (pareto.h) of the designs on the figures and on
// the design parameters to keep small (a baseline, an image width), per condition.
//
//   - name: answer
//     type: design_answer
//     params:
//       designs: designs                        # the swept stage of the designs
//       figures:                                # the target: each figure at most its max
//         - {name: "error at 5 m (%)", stage: designs, metric: d5m.optimal_worst_azimuth_pct, max:
//         2}
//         - {name: "calibration (px)", stage: calibration, metric: table1.mean_px, max: 0.05}
//       parameters:                             # the design's params (dotted keys), shown;
//         - {name: "baseline (m)", key: baseline, minimise: true}   # minimise: on the front too
//       conditions: [n02, n05]                  # optional: a front per label part (e.g. noise)
//
// Metrics: meeting_target (count), target_met.<design> and on_front.<design> (1 or 0), front_size.
// Reads the earlier stages' results only: it runs as well after a merge of cached variants
// (--variant-cache, scripts/slurm_sweep.sh) as after a local run.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "omni3d/io/error.h"
#include "omni3d/reports/format.h"
#include "pareto.h"
#include "stages.h"

namespace omni3d {
namespace {

using nlohmann::json;

struct Figure {
  std::string name, stage, metric;
  double max = 0.0;
};

struct Parameter {
  std::string name, key;
  bool minimise = false;
};

struct Design {
  std::string label, condition;
  std::vector<double> figures, parameters;
  double worst_ratio = NAN;  // the largest of figure / its max: at most 1 meets the target
  bool meets = false, on_front = false;
};

std::vector<std::string> label_parts(const std::string& label) {
  std::vector<std::string> parts;
  std::stringstream in(label);
  for (std::string part; std::getline(in, part, '_');) parts.push_back(part);
  return parts;
}

bool has_part(const std::string& label, const std::string& part) {
  const std::vector<std::string> parts = label_parts(label);
  return std::find(parts.begin(), parts.end(), part) != parts.end();
}

// The value at a dotted key ("d5m.optimal_mean_pct", "sensor.camera.width") or NaN; params hold
// their scalars as text.
double value_at(const json& object, const std::string& dotted) {
  std::string pointer = "/" + dotted;
  std::replace(pointer.begin(), pointer.end(), '.', '/');
  const json::json_pointer at(pointer);
  if (!object.contains(at)) return NAN;
  const json& v = object[at];
  if (v.is_number()) return v.get<double>();
  if (!v.is_string()) return NAN;
  try {
    return std::stod(v.get<std::string>());
  } catch (const std::exception&) {
    return NAN;
  }
}

const json& swept_stage(const json& stages, const std::string& name, const ConfigNode& where) {
  if (!stages.contains(name)) throw where.error("no earlier stage is named '" + name + "'");
  const json& stage = stages[name];
  if (!stage.contains("metrics") || !stage["metrics"].contains("variants")) {
    throw where.error("stage '" + name + "' is not swept (it has no variants)");
  }
  return stage;
}

// The variant of `stage` for a design: its own label, or the one whose parts it all has.
const json& variant_for(const json& stage, const std::string& design, const ConfigNode& where) {
  const json& variants = stage["metrics"]["variants"];
  if (variants.contains(design)) return variants[design];
  const json* found = nullptr;
  for (auto it = variants.begin(); it != variants.end(); ++it) {
    const std::vector<std::string> parts = label_parts(it.key());
    if (!std::all_of(parts.begin(), parts.end(),
                     [&](const std::string& p) { return has_part(design, p); })) {
      continue;
    }
    if (found) throw where.error("two variants match the design " + design);
    found = &it.value();
  }
  if (!found) throw where.error("no variant matches the design " + design);
  return *found;
}

std::vector<Figure> read_figures(const ConfigNode& params) {
  std::vector<Figure> figures;
  for (const ConfigNode& f : params.at("figures").items()) {
    figures.push_back({f.get_or<std::string>("name", f.at("metric").as_string()),
                       f.at("stage").as_string(), f.at("metric").as_string(),
                       f.at("max").as_double(1e-300)});
  }
  if (figures.empty()) throw params.at("figures").error("give at least one figure");
  return figures;
}

std::vector<Parameter> read_parameters(const ConfigNode& params) {
  std::vector<Parameter> out;
  if (const auto list = params.find("parameters")) {
    for (const ConfigNode& p : list->items()) {
      out.push_back({p.get_or<std::string>("name", p.at("key").as_string()),
                     p.at("key").as_string(), p.get_or<bool>("minimise", false)});
    }
  }
  return out;
}

}  // namespace

namespace {

struct Answer {
  std::vector<Figure> figures;
  std::vector<Parameter> parameters;
  std::vector<std::string> conditions;
  std::vector<Design> designs;
};

// Every design's figures and parameters, from the earlier stages' results.
std::vector<Design> read_designs(const ConfigNode& params, const Answer& a, const json& stages) {
  const json& designs = swept_stage(stages, params.at("designs").as_string(), params.at("designs"));
  std::vector<Design> out;
  for (auto it = designs["metrics"]["variants"].begin(); it != designs["metrics"]["variants"].end();
       ++it) {
    Design d;
    d.label = it.key();
    for (const std::string& c : a.conditions) {
      if (has_part(d.label, c)) d.condition = c;
    }
    if (!a.conditions.empty() && d.condition.empty()) continue;
    for (const Figure& f : a.figures) {
      const ConfigNode where = params.at("figures");
      d.figures.push_back(
          value_at(variant_for(swept_stage(stages, f.stage, where), d.label, where), f.metric));
    }
    const json variant_params =
        designs.value("variant_params", json::object()).value(d.label, json());
    for (const Parameter& p : a.parameters) d.parameters.push_back(value_at(variant_params, p.key));
    d.meets = true;
    d.worst_ratio = -INFINITY;
    for (size_t k = 0; k < a.figures.size(); ++k) {
      d.meets = d.meets && std::isfinite(d.figures[k]) && d.figures[k] <= a.figures[k].max;
      const double ratio = d.figures[k] / a.figures[k].max;
      d.worst_ratio = std::isnan(ratio) ? ratio : std::max(d.worst_ratio, ratio);
    }
    out.push_back(std::move(d));
  }
  return out;
}

// The front of each condition over the figures and the parameters to minimise (a design without
// a value for one of them is on no front).
void mark_fronts(Answer* a) {
  std::vector<std::string> conditions = a->conditions;
  if (conditions.empty()) conditions.push_back("");
  for (const std::string& c : conditions) {
    std::vector<Design*> members;
    std::vector<std::vector<double>> objectives;
    for (Design& d : a->designs) {
      std::vector<double> o = d.figures;
      for (size_t k = 0; k < a->parameters.size(); ++k) {
        if (a->parameters[k].minimise) o.push_back(d.parameters[k]);
      }
      if (d.condition != c ||
          !std::all_of(o.begin(), o.end(), [](double v) { return std::isfinite(v); })) {
        continue;
      }
      members.push_back(&d);
      objectives.push_back(o);
    }
    const std::vector<bool> front = stages::pareto_front(objectives);
    for (size_t i = 0; i < members.size(); ++i) members[i]->on_front = front[i];
  }
}

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json design_row(const Design& d, bool with_condition) {
  json row = json::array({d.label});
  if (with_condition) row.push_back(d.condition);
  for (double p : d.parameters) row.push_back(number(p));
  for (double f : d.figures) row.push_back(number(f));
  row.push_back(number(d.worst_ratio));
  row.push_back(d.meets);
  row.push_back(d.on_front);
  return row;
}

json answer_tables(const Answer& a) {
  const bool with_condition = !a.conditions.empty();
  json columns = json::array({"design"});
  if (with_condition) columns.push_back("condition");
  for (const Parameter& p : a.parameters) columns.push_back(p.name);
  std::string target;
  for (const Figure& f : a.figures) {
    columns.push_back(f.name);
    target += (target.empty() ? "" : " and ") + f.name + " <= " + reports::format_number(f.max);
  }
  columns.push_back("largest figure / its max");
  columns.push_back("meets the target");
  columns.push_back("on the Pareto front");
  json meeting = json::array(), front = json::array(), all = json::array();
  for (const Design& d : a.designs) {
    all.push_back(design_row(d, with_condition));
    if (d.meets) meeting.push_back(all.back());
    if (d.on_front) front.push_back(all.back());
  }
  const auto closest =
      std::min_element(a.designs.begin(), a.designs.end(), [](const Design& x, const Design& y) {
        return x.worst_ratio < y.worst_ratio ||
               (std::isnan(y.worst_ratio) && !std::isnan(x.worst_ratio));
      });
  std::string meeting_note = std::to_string(meeting.size()) + " of " +
                             std::to_string(a.designs.size()) +
                             " designs meet every figure of the target.";
  if (meeting.empty() && closest != a.designs.end() && std::isfinite(closest->worst_ratio)) {
    meeting_note += " The closest is " + closest->label + ": its largest figure is " +
                    reports::format_number(closest->worst_ratio) + " times its bound.";
  }
  std::string minimised;
  for (const Parameter& p : a.parameters) {
    if (p.minimise) minimised += ", " + p.name;
  }
  return json::array({{{"title", "Designs that meet the target: " + target},
                       {"columns", columns},
                       {"rows", meeting},
                       {"note", meeting_note}},
                      {{"title", "Pareto front"},
                       {"columns", columns},
                       {"rows", front},
                       {"note", "The designs that no other design" +
                                    std::string(with_condition ? " of the same condition" : "") +
                                    " matches or beats in every one of: the target's figures" +
                                    minimised + " (all smaller is better), and beats in one."}},
                      {{"title", "Every design"}, {"columns", columns}, {"rows", all}}});
}

}  // namespace

namespace {

// Per condition: every design by its first two figures (or its first figure and first
// parameter), the front's designs named, the target's box.
json front_panel(const Answer& a, const std::string& condition) {
  const bool two = a.figures.size() > 1;
  if (!two && a.parameters.empty()) return nullptr;
  auto y_of = [&](const Design& d) { return two ? d.figures[1] : d.parameters[0]; };
  json x = json::array(), y = json::array(), series = json::array();
  for (const Design& d : a.designs) {
    if (d.condition != condition || !std::isfinite(d.figures[0]) || !std::isfinite(y_of(d))) {
      continue;
    }
    x.push_back(d.figures[0]), y.push_back(y_of(d));
    if (d.on_front) {
      series.push_back({{"label", d.label + (d.meets ? " (meets)" : "")},
                        {"x", {d.figures[0]}},
                        {"y", {y_of(d)}},
                        {"style", "points"},
                        {"marker", d.meets ? "*" : "o"}});
    }
  }
  if (x.empty()) return nullptr;
  series.insert(
      series.begin(),
      json{{"label", "designs"}, {"x", x}, {"y", y}, {"style", "points"}, {"color", "#999999"}});
  if (two) {
    const double fx = a.figures[0].max, fy = a.figures[1].max;
    series.push_back(
        {{"label", "target"}, {"x", {0, fx, fx}}, {"y", {fy, fy, 0}}, {"color", "#d62728"}});
  }
  return {{"kind", "xy"},
          {"series", series},
          {"title", condition.empty() ? "every design" : "condition " + condition},
          {"xlabel", a.figures[0].name},
          {"ylabel", two ? a.figures[1].name : a.parameters[0].name},
          {"legend", "best"}};
}

json answer_metrics(const Answer& a) {
  json met = json::object(), front = json::object();
  int meeting = 0, front_size = 0;
  for (const Design& d : a.designs) {
    met[d.label] = d.meets ? 1 : 0;
    front[d.label] = d.on_front ? 1 : 0;
    meeting += d.meets;
    front_size += d.on_front;
  }
  return {{"meeting_target", meeting},
          {"target_met", met},
          {"on_front", front},
          {"front_size", front_size}};
}

}  // namespace

json run_design_answer_stage(const ConfigNode& params, StageContext& ctx) {
  Answer a;
  params.at("designs").as_string();
  a.figures = read_figures(params);
  a.parameters = read_parameters(params);
  if (const auto c = params.find("conditions")) {
    for (const ConfigNode& item : c->items()) a.conditions.push_back(item.as_string());
  }
  ctx.params_read();
  if (!ctx.earlier_stages) throw params.error("design_answer needs the earlier stages' results");
  a.designs = read_designs(params, a, *ctx.earlier_stages);
  if (a.designs.empty()) throw params.at("designs").error("no design (of these conditions)");
  mark_fronts(&a);
  json panels = json::array();
  for (const std::string& c : a.conditions.empty() ? std::vector<std::string>{""} : a.conditions) {
    if (json panel = front_panel(a, c); !panel.is_null()) panels.push_back(panel);
  }
  json figures = json::array();
  if (!panels.empty()) {
    figures.push_back({{"name", "pareto_front"},
                       {"title", "The designs against the target's figures"},
                       {"caption",
                        "Grey: every design; named: the Pareto front (a star: it also "
                        "meets the target); red: the target's bounds."},
                       {"panels", panels}});
  }
  return {{"metrics", answer_metrics(a)},
          {"tables", answer_tables(a)},
          {"files", json::array()},
          {"figures", figures}};
}

}  // namespace omni3d
