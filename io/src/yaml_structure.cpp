#include "yaml_structure.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include "omni3d/io/error.h"
#include "omni3d/io/limits.h"

namespace omni3d::detail {

namespace {

int line_of(const YAML::Mark& mark) { return mark.line >= 0 ? mark.line + 1 : 0; }

class StructureChecker : public YAML::EventHandler {
 public:
  explicit StructureChecker(std::string file) : file_(std::move(file)) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (documents_++ > 0) record(mark, "", "a second YAML document ('---'): one file holds one");
  }
  void OnDocumentEnd() override {}
  int documents() const { return documents_; }

  // The first error found, once the whole stream has parsed (a syntax error comes first).
  void throw_first_error() const {
    if (first_error_) throw *first_error_;
  }

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    leaf(mark, anchor, Kind::kNull, "");
  }
  void OnScalar(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                const std::string& value) override {
    leaf(mark, anchor, Kind::kScalar, value);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const std::string path = enter(mark, Kind::kAlias, "");
    for (const Open& open : stack_) {
      if (open.anchor == anchor) {
        record(mark, path,
               "an alias to a node that contains it (a cycle); aliases must not refer "
               "to themselves");
      }
    }
    // Capped, so that the counts stay far from overflowing however deep the aliases nest.
    const std::int64_t size = std::min(anchor_size_[anchor], limits::kMaxYamlAliasNodes + 1);
    expanded_ += size - 1;
    alias_nodes_ += size;
    if (alias_nodes_ > limits::kMaxYamlAliasNodes) {
      record(mark, path,
             "aliases expand to more than " + std::to_string(limits::kMaxYamlAliasNodes) +
                 " nodes (the limit; is this an alias bomb?)");
    }
    leave();
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value /*style*/) override {
    open(mark, anchor, false);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value /*style*/) override {
    open(mark, anchor, true);
  }
  void OnMapEnd() override { close(); }

 private:
  enum class Kind { kNull, kScalar, kAlias, kCollection };
  struct Open {
    bool is_map = false;
    YAML::anchor_t anchor = YAML::NullAnchor;
    std::int64_t expanded_at_start = 0;
    std::string path;
    bool expect_key = true;  // maps: the next node is a key
    std::string last_key;    // maps: the key of the value that comes next
    std::map<std::string, int> key_lines;
    int items = 0;  // sequences: items so far
  };

  // Errors other than depth wait for the end of the stream: a syntax error there is the real
  // fault (an unclosed bracket reads as a mapping used as a key first).
  void record(const YAML::Mark& mark, const std::string& path, const std::string& message) {
    if (!first_error_) first_error_ = InputError(file_, line_of(mark), path, message);
  }
  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& path,
                         const std::string& message) const {
    throw InputError(file_, line_of(mark), path, message);
  }

  static std::string join(const std::string& parent, const std::string& key) {
    return parent.empty() ? key : parent + "." + key;
  }

  // Checks the node that starts at `mark` against its parent; returns its key path.
  std::string enter(const YAML::Mark& mark, Kind kind, const std::string& value) {
    ++expanded_;
    if (stack_.empty()) return "";
    Open& parent = stack_.back();
    if (!parent.is_map) return parent.path + "[" + std::to_string(parent.items) + "]";
    if (!parent.expect_key) return join(parent.path, parent.last_key);
    if (kind == Kind::kCollection) {
      record(mark, parent.path,
             "a mapping or a sequence used as a key; keys must be plain strings");
    }
    if (kind == Kind::kAlias) record(mark, parent.path, "an alias used as a key");
    if (kind == Kind::kNull) record(mark, parent.path, "an empty or null key");
    const std::string path = join(parent.path, value);
    const auto [first, inserted] = parent.key_lines.emplace(value, line_of(mark));
    if (!inserted) {
      record(mark, path,
             "duplicate key (first given at line " + std::to_string(first->second) + ")");
    }
    parent.last_key = value;
    return path;
  }

  // After a node ends: its parent expects the next key, value or item.
  void leave() {
    if (stack_.empty()) return;
    Open& parent = stack_.back();
    if (parent.is_map) {
      parent.expect_key = !parent.expect_key;
    } else {
      ++parent.items;
    }
  }

  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor, Kind kind, const std::string& value) {
    enter(mark, kind, value);
    if (anchor != YAML::NullAnchor) anchor_size_[anchor] = 1;
    leave();
  }

  void open(const YAML::Mark& mark, YAML::anchor_t anchor, bool is_map) {
    const std::string path = enter(mark, Kind::kCollection, "");
    if (static_cast<int>(stack_.size()) >= limits::kMaxYamlDepth) {
      fail(mark, path,
           "nested deeper than " + std::to_string(limits::kMaxYamlDepth) + " levels (the limit)");
    }
    Open node;
    node.is_map = is_map;
    node.anchor = anchor;
    node.expanded_at_start = expanded_;
    node.path = path;
    stack_.push_back(std::move(node));
  }

  void close() {
    const Open node = std::move(stack_.back());
    stack_.pop_back();
    if (node.anchor != YAML::NullAnchor) {
      anchor_size_[node.anchor] = expanded_ - node.expanded_at_start + 1;
    }
    leave();
  }

  std::string file_;
  int documents_ = 0;
  std::vector<Open> stack_;
  std::map<YAML::anchor_t, std::int64_t> anchor_size_;  // nodes of each anchored node, expanded
  std::int64_t expanded_ = 0;                           // nodes so far, aliases expanded
  std::int64_t alias_nodes_ = 0;                        // of which added by aliases
  std::optional<InputError> first_error_;
};

}  // namespace

void check_yaml_structure(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  StructureChecker checker(file);
  // yaml-cpp 0.7 can hand out documents forever without reading on (", d" does, found by the
  // scenario fuzzer): a file holds one document, so the second is already the error; stop there.
  while (parser.HandleNextDocument(checker) && checker.documents() < 2) {
  }
  checker.throw_first_error();
}

}  // namespace omni3d::detail
