#pragma once
// Checks that yaml-cpp leaves to its users, run on the event stream before a document is built:
// one document per file; keys are plain strings given once per mapping; nesting at most
// limits::kMaxYamlDepth deep; an alias never refers to a node that contains it (a cycle) and
// aliases add at most limits::kMaxYamlAliasNodes nodes when expanded (no "billion laughs").
// Each failure is an InputError naming `file`, the line and the key path; a YAML syntax error
// anywhere in the file (a yaml-cpp exception) is reported instead, as it is the real fault.
#include <string>

namespace omni3d::detail {

void check_yaml_structure(const std::string& text, const std::string& file);

}  // namespace omni3d::detail
