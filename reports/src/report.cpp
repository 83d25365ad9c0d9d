// The report is built once as a list of blocks (headings, paragraphs, tables) from the metrics
// JSON, then rendered as Markdown or HTML, so both formats always say the same thing.
#include "omni3d/reports/report.h"

#include <cctype>
#include <string_view>

#include "omni3d/reports/format.h"

namespace omni3d::reports {
namespace {

using nlohmann::json;

struct Block {
  enum Kind { kHeading, kParagraph, kTable, kFigure } kind = kParagraph;
  int level = 1;     // headings
  std::string text;  // heading or paragraph text; table title
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::string note;   // under a table or a figure
  std::string image;  // figures: the PNG, relative to the report
  std::string link;   // headings: the heading links there
  // Tables: row i's cell in link_column links to row_links[i] (when row_links is not empty).
  std::vector<std::string> row_links;
  size_t link_column = 0;
};

// A table cell's link ("" when none).
std::string cell_link(const Block& b, size_t row, size_t column) {
  return column == b.link_column && row < b.row_links.size() ? b.row_links[row] : "";
}

Block heading(int level, std::string text) {
  Block b;
  b.kind = Block::kHeading;
  b.level = level;
  b.text = std::move(text);
  return b;
}

Block paragraph(std::string text) {
  Block b;
  b.text = std::move(text);
  return b;
}

std::string string_or(const json& object, const char* key, const std::string& fallback) {
  auto it = object.find(key);
  return (it != object.end() && it->is_string()) ? it->get<std::string>() : fallback;
}

// Nested metrics as "key.sub" rows; arrays of numbers are printed inline.
void flatten_metrics(const json& value, const std::string& prefix,
                     std::vector<std::vector<std::string>>* rows) {
  if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it) {
      flatten_metrics(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), rows);
    }
    return;
  }
  if (value.is_array()) {
    std::string cells;
    for (const json& item : value) cells += (cells.empty() ? "" : ", ") + format_cell(item);
    rows->push_back({prefix, "[" + cells + "]"});
    return;
  }
  rows->push_back({prefix, format_cell(value)});
}

Block table_block(const json& table) {
  Block b;
  b.kind = Block::kTable;
  b.text = string_or(table, "title", "");
  b.note = string_or(table, "note", "");
  if (table.contains("columns")) {
    for (const json& c : table["columns"]) b.columns.push_back(format_cell(c));
  }
  if (table.contains("rows")) {
    for (const json& row : table["rows"]) {
      std::vector<std::string> cells;
      for (const json& cell : row) cells.push_back(format_cell(cell));
      b.rows.push_back(std::move(cells));
    }
  }
  return b;
}

Block checks_block(const json& checks) {
  Block b;
  b.kind = Block::kTable;
  bool with_baseline = false;
  for (const json& c : checks) with_baseline = with_baseline || c.contains("baseline");
  b.columns = {"metric", "threshold", "value", "result", "why"};
  if (with_baseline) b.columns.insert(b.columns.begin() + 3, "baseline (tolerance)");
  int failed = 0;
  for (const json& c : checks) {
    std::string threshold;
    if (c.contains("min")) threshold += ">= " + format_cell(c["min"]);
    if (c.contains("max")) {
      threshold += threshold.empty() ? "<= " : ", <= ";
      threshold += format_cell(c["max"]);
    }
    const bool passed = c.value("passed", false);
    if (!passed) ++failed;
    b.rows.push_back({string_or(c, "metric", ""), threshold,
                      c.contains("value") ? format_cell(c["value"]) : "missing",
                      passed ? "pass" : "FAIL", string_or(c, "why", "")});
    if (!with_baseline) continue;
    const std::string base = c.contains("baseline") ? format_cell(c["baseline"]) + " (" +
                                                          format_cell(c["tolerance"]) + ")"
                                                    : "none";
    b.rows.back().insert(b.rows.back().begin() + 3, base);
  }
  b.text = std::to_string(checks.size() - failed) + " of " + std::to_string(checks.size()) +
           " checks passed";
  return b;
}

std::vector<std::string> stage_order(const json& metrics) {
  std::vector<std::string> order;
  if (metrics.contains("stage_order")) {
    for (const json& name : metrics["stage_order"]) order.push_back(name.get<std::string>());
  } else if (metrics.contains("stages")) {
    for (auto it = metrics["stages"].begin(); it != metrics["stages"].end(); ++it) {
      order.push_back(it.key());
    }
  }
  return order;
}

// A stage's figure (figures.h): <stage>/<name>.png below the report's folder.
Block figure_block(const json& figure, const std::string& stage_path) {
  Block b;
  b.kind = Block::kFigure;
  b.text = string_or(figure, "title", string_or(figure, "name", ""));
  b.note = string_or(figure, "caption", "");
  b.image = stage_path + "/" + string_or(figure, "name", "") + ".png";
  return b;
}

// What the run used and what ran it: the scenario's inputs of each stage (files, sensor) and the
// software versions.
std::string params_text(const json& params, const std::string& prefix) {
  std::string out;
  for (auto it = params.begin(); it != params.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    std::string text;
    if (it->is_object()) {
      text = params_text(*it, key);
    } else if (it->is_array()) {
      text = key + " = (" + std::to_string(it->size()) + " items)";
    } else {
      text = key + " = " + format_cell(*it);
    }
    if (!text.empty()) out += (out.empty() ? "" : "; ") + text;
  }
  return out;
}

std::string software_text(const json& software) {
  std::string out;
  for (auto it = software.begin(); it != software.end(); ++it) {
    out += (out.empty() ? "" : ", ") + it.key() + " " + format_cell(*it);
  }
  return out;
}

// tables_only: the stage tables and the checks, without the metric listings (for --print).
// path_prefix: where the scenario's folder is relative to the report ("" or "<scenario>/").
void scenario_blocks(const json& metrics, int level, bool tables_only,
                     const std::string& path_prefix, std::vector<Block>* out) {
  // A report that is not a scenario's (the calibration report) has its own title.
  out->push_back(heading(
      level, string_or(metrics, "title", "Scenario " + string_or(metrics, "scenario", "?"))));
  if (!tables_only) {
    const std::string description = string_or(metrics, "description", "");
    if (!description.empty()) out->push_back(paragraph(description));
    std::string origin = "File " + string_or(metrics, "file", "?");
    if (metrics.contains("seed")) origin += ", seed " + format_cell(metrics["seed"]);
    out->push_back(paragraph(origin + "."));
    if (metrics.contains("overrides")) {
      std::string set;
      for (const json& o : metrics["overrides"]) set += (set.empty() ? "" : ", ") + format_cell(o);
      out->push_back(paragraph("Changed for this run (--set): " + set + "."));
    }
    if (metrics.contains("software")) {
      out->push_back(paragraph("Software: " + software_text(metrics["software"]) + "."));
    }
  }
  const json stages = metrics.value("stages", json::object());
  for (const std::string& name : stage_order(metrics)) {
    if (!stages.contains(name)) continue;
    const json& stage = stages[name];
    out->push_back(
        heading(level + 1, "Stage " + name + " (" + string_or(stage, "type", "?") + ")"));
    if (!tables_only && stage.contains("params") && !stage["params"].empty()) {
      out->push_back(paragraph("Inputs: " + params_text(stage["params"], "") + "."));
    }
    if (stage.contains("tables")) {
      for (const json& table : stage["tables"]) out->push_back(table_block(table));
    }
    if (tables_only) continue;
    for (const json& figure : stage.value("figures", json::array())) {
      out->push_back(figure_block(figure, path_prefix + name));
    }
    Block listing;
    listing.kind = Block::kTable;
    listing.text = "Metrics";
    listing.columns = {"metric", "value"};
    flatten_metrics(stage.value("metrics", json::object()), name, &listing.rows);
    out->push_back(listing);
    if (stage.contains("files") && !stage["files"].empty()) {
      std::string files;
      for (const json& f : stage["files"]) {
        files += (files.empty() ? "" : ", ") + name + "/" + f.get<std::string>();
      }
      out->push_back(paragraph("Files: " + files + "."));
    }
  }
  if (metrics.contains("checks")) {
    out->push_back(heading(level + 1, "Checks"));
    out->push_back(checks_block(metrics["checks"]));
  }
}

// Text that Markdown renders as itself, on one line: no raw HTML or entity (a '<' before a tag
// name, '&' before a name), no link, image, code, emphasis or table cell break ('|').
std::string escape_markdown(const std::string& text) {
  const auto alnum = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; };
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const char prev = i > 0 ? text[i - 1] : ' ', next = i + 1 < text.size() ? text[i + 1] : ' ';
    if (c == '\n' || c == '\r') {
      out += ' ';
      continue;
    }
    const bool tag = c == '<' && (alnum(next) || next == '/' || next == '!' || next == '?');
    const bool entity = c == '&' && (alnum(next) || next == '#');
    const bool emphasis = c == '_' && !(alnum(prev) && alnum(next));  // mean_px stays as it is
    if (tag || entity || emphasis || std::string_view("\\`*[]|~").find(c) != std::string::npos) {
      out += '\\';
    }
    out += c;
  }
  return out;
}

// A paragraph's text, escaped, that cannot open a heading, list, quote or rule either.
std::string escape_markdown_paragraph(const std::string& text) {
  const std::string out = escape_markdown(text);
  if (!out.empty() && std::string_view("#-+=>").find(out[0]) != std::string::npos) {
    return "\\" + out;
  }
  return out;
}

std::string render_markdown(const std::vector<Block>& blocks) {
  std::string out;
  for (const Block& b : blocks) {
    if (b.kind == Block::kHeading) {
      const std::string text = b.link.empty() ? escape_markdown(b.text)
                                              : "[" + escape_markdown(b.text) + "](" + b.link + ")";
      out += std::string(b.level, '#') + " " + text + "\n\n";
    } else if (b.kind == Block::kParagraph) {
      out += escape_markdown_paragraph(b.text) + "\n\n";
    } else if (b.kind == Block::kFigure) {
      out += "![" + escape_markdown(b.text) + "](" + b.image + ")\n\n";
      if (!b.note.empty()) out += "*" + escape_markdown(b.note) + "*\n\n";
    } else {
      if (!b.text.empty()) out += "**" + escape_markdown(b.text) + "**\n\n";
      size_t width = b.columns.size();
      for (const auto& row : b.rows) width = std::max(width, row.size());
      if (width == 0) continue;
      auto line = [&](const std::vector<std::string>& cells, size_t row) {
        out += "|";
        for (size_t i = 0; i < width; ++i) {
          const std::string cell = escape_markdown(i < cells.size() ? cells[i] : "");
          const std::string link = cell_link(b, row, i);
          out += " " + (link.empty() ? cell : "[" + cell + "](" + link + ")") + " |";
        }
        out += "\n";
      };
      line(b.columns, b.rows.size());
      out += "|";
      for (size_t i = 0; i < width; ++i) out += i == 0 ? " --- |" : " ---: |";
      out += "\n";
      for (size_t r = 0; r < b.rows.size(); ++r) line(b.rows[r], r);
      out += "\n";
      if (!b.note.empty()) out += escape_markdown_paragraph(b.note) + "\n\n";
    }
  }
  return out;
}

// Escaped text, inside <a href> when there is a link.
std::string linked_html(const std::string& text, const std::string& link) {
  if (link.empty()) return escape_markup(text);
  return "<a href=\"" + escape_markup(link) + "\">" + escape_markup(text) + "</a>";
}

std::string render_html(const std::vector<Block>& blocks, const std::string& title) {
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
      escape_markup(title) +
      "</title>\n<style>\nbody{font-family:sans-serif;max-width:60em;margin:2em auto;}\n"
      "table{border-collapse:collapse;margin:0.5em 0;}\n"
      "th,td{border:1px solid #bbb;padding:0.2em 0.6em;}\ntd{text-align:right;}\n"
      "td:first-child{text-align:left;}\ncaption{font-weight:bold;text-align:left;}\n"
      "figure{margin:1em 0;}\nfigure img{max-width:100%;}\n"
      "</style>\n</head>\n<body>\n";
  for (const Block& b : blocks) {
    if (b.kind == Block::kHeading) {
      const std::string tag = "h" + std::to_string(std::min(b.level, 6));
      out.append("<").append(tag).append(">").append(linked_html(b.text, b.link));
      out.append("</").append(tag).append(">\n");
    } else if (b.kind == Block::kParagraph) {
      out += "<p>" + escape_markup(b.text) + "</p>\n";
    } else if (b.kind == Block::kFigure) {
      out += "<figure>\n<img src=\"" + escape_markup(b.image) + "\" alt=\"" +
             escape_markup(b.text) + "\">\n<figcaption><b>" + escape_markup(b.text) + "</b>" +
             (b.note.empty() ? "" : " " + escape_markup(b.note)) + "</figcaption>\n</figure>\n";
    } else {
      out += "<table>\n";
      if (!b.text.empty()) out += "<caption>" + escape_markup(b.text) + "</caption>\n";
      out += "<tr>";
      for (const auto& c : b.columns) out += "<th>" + escape_markup(c) + "</th>";
      out += "</tr>\n";
      for (size_t r = 0; r < b.rows.size(); ++r) {
        out += "<tr>";
        for (size_t i = 0; i < b.rows[r].size(); ++i) {
          out += "<td>" + linked_html(b.rows[r][i], cell_link(b, r, i)) + "</td>";
        }
        out += "</tr>\n";
      }
      out += "</table>\n";
      if (!b.note.empty()) out += "<p><small>" + escape_markup(b.note) + "</small></p>\n";
    }
  }
  return out + "</body>\n</html>\n";
}

}  // namespace

std::string markdown_report(const json& metrics) {
  std::vector<Block> blocks;
  scenario_blocks(metrics, 1, false, "", &blocks);
  return render_markdown(blocks);
}

std::string html_report(const json& metrics) {
  std::vector<Block> blocks;
  scenario_blocks(metrics, 1, false, "", &blocks);
  return render_html(blocks, string_or(metrics, "scenario", "omni3d report"));
}

std::string markdown_tables(const json& metrics) {
  std::vector<Block> blocks;
  scenario_blocks(metrics, 1, true, "", &blocks);
  return render_markdown(blocks);
}

namespace {
std::vector<Block> combined_blocks(const std::vector<json>& metrics, const std::string& title) {
  std::vector<Block> blocks{heading(1, title)};
  std::string list;
  for (const json& m : metrics) list += (list.empty() ? "" : ", ") + string_or(m, "scenario", "?");
  blocks.push_back(paragraph(std::to_string(metrics.size()) + " scenarios: " + list + "."));
  for (const json& m : metrics) {
    scenario_blocks(m, 2, false, string_or(m, "scenario", "?") + "/", &blocks);
  }
  return blocks;
}
}  // namespace

std::string markdown_combined(const std::vector<json>& metrics, const std::string& title) {
  return render_markdown(combined_blocks(metrics, title));
}

std::string html_combined(const std::vector<json>& metrics, const std::string& title) {
  return render_html(combined_blocks(metrics, title), title);
}

namespace {
// "3 of 4 passed, 1 FAILED", "2 of 2 passed" or "not run".
std::string checks_summary(const json& metrics) {
  if (!metrics.contains("checks")) return "not run";
  size_t passed = 0;
  for (const json& c : metrics["checks"]) passed += c.value("passed", false) ? 1 : 0;
  const size_t failed = metrics["checks"].size() - passed;
  return std::to_string(passed) + " of " + std::to_string(metrics["checks"].size()) + " passed" +
         (failed > 0 ? ", " + std::to_string(failed) + " FAILED" : "");
}

// What the front page says first: how many scenarios and checks, and how many of these passed.
std::string run_summary(const std::vector<json>& metrics) {
  size_t checks = 0, passed = 0;
  bool any = false;
  for (const json& m : metrics) {
    if (!m.contains("checks")) continue;
    any = true;
    for (const json& c : m["checks"]) {
      ++checks;
      passed += c.value("passed", false) ? 1 : 0;
    }
  }
  std::string text =
      std::to_string(metrics.size()) + (metrics.size() == 1 ? " scenario; " : " scenarios; ");
  if (!any) return text + "no checks were run (omni3d run --check runs them).";
  text += std::to_string(passed) + " of " + std::to_string(checks) + " checks passed";
  return text + (passed < checks ? " (" + std::to_string(checks - passed) + " failed)." : ".");
}

Block contents_block(const std::vector<json>& metrics) {
  Block b;
  b.kind = Block::kTable;
  b.text = "Scenarios";
  b.columns = {"scenario", "checks"};  // the descriptions are in the reports it links
  for (const json& m : metrics) {
    const std::string name = string_or(m, "scenario", "?");
    b.rows.push_back({name, checks_summary(m)});
    b.row_links.push_back(name + "/report.html");
  }
  return b;
}
}  // namespace

std::string html_index(const std::vector<json>& metrics, const std::string& title) {
  std::vector<Block> blocks{heading(1, title), paragraph(run_summary(metrics)),
                            contents_block(metrics)};
  for (const json& m : metrics) {
    const size_t first = blocks.size();
    const std::string name = string_or(m, "scenario", "?");
    scenario_blocks(m, 2, true, name + "/", &blocks);
    blocks[first].link = name + "/report.html";  // the scenario's heading
  }
  return render_html(blocks, title);
}

}  // namespace omni3d::reports
