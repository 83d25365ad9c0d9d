#pragma once
// One number format for every report: up to 5 significant digits ("%.5g"), so 0.24, 99.948 and
// 1.2346e-07 print as the paper prints them, integers print exactly, and a missing value (JSON
// null, e.g. a paper value that does not exist) prints as an en dash.
//
//   format_number(594.60) == "594.6";  format_cell(nullptr) == "–";  format_cell(true) == "yes"
#include <string>

#include <nlohmann/json.hpp>

namespace omni3d::reports {

std::string format_number(double value);
std::string format_cell(const nlohmann::json& value);
// Escapes &, <, >, " and ' for XML and HTML text and attribute values.
std::string escape_markup(const std::string& text);

}  // namespace omni3d::reports
