#pragma once
// Reports are written from a scenario's metrics JSON alone (the content of metrics.json):
//
//   {"scenario": "mirror_fidelity", "description": "...", "file": "scenarios/...yaml", "seed": 1,
//    "stage_order": ["fidelity"],
//    "stages": {"fidelity": {"type": "mirror_fidelity", "metrics": {...}, "tables": [...],
//                            "files": [...]}},
//    "checks": [{"metric": "fidelity.max_px", "max": 1e-6, "value": 3e-9, "passed": true,
//                "why": "...", "message": "..."}]}        // only when the checks were run
//
// A table is {"title", "columns": [...], "rows": [[cell, ...], ...], "note"}; cells are strings,
// numbers, booleans or null. Stages put the paper's value in a column beside ours.
//
//   write_file_atomic(dir / "report.md", markdown_report(metrics));
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace omni3d::reports {

// One scenario.
std::string markdown_report(const nlohmann::json& metrics);
std::string html_report(const nlohmann::json& metrics);
// Several scenarios in one document, in the given order.
std::string markdown_combined(const std::vector<nlohmann::json>& metrics, const std::string& title);
std::string html_combined(const std::vector<nlohmann::json>& metrics, const std::string& title);
// Only the tables (and the checks) of one scenario, as Markdown: what `omni3d run --print` shows.
std::string markdown_tables(const nlohmann::json& metrics);
// The front page of a run of several scenarios (index.html): how many checks passed, a contents
// table linking each scenario's report (<scenario>/report.html) with its checks, then each
// scenario's tables (the paper's values beside ours) and checks, in the given order.
std::string html_index(const std::vector<nlohmann::json>& metrics, const std::string& title);

}  // namespace omni3d::reports
