#include "omni3d/io/json_file.h"

#include <algorithm>
#include <string>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/limits.h"

namespace omni3d {
namespace {

using nlohmann::json;

// nlohmann's own DOM builder, but keeping the byte offset of the first error: a number that
// overflows is an out_of_range exception that carries no position of its own.
class PositionedBuilder : public nlohmann::detail::json_sax_dom_parser<json> {
 public:
  explicit PositionedBuilder(json& root) : json_sax_dom_parser(root, false) {}
  template <class Exception>
  bool parse_error(std::size_t position, const std::string& /*token*/, const Exception& e) {
    failed_ = true;
    position_ = position;
    message_ = e.what();
    return false;
  }
  bool failed() const { return failed_; }
  std::size_t position() const { return position_; }
  const std::string& message() const { return message_; }

 private:
  bool failed_ = false;
  std::size_t position_ = 0;
  std::string message_;
};

// "[json.exception.parse_error.101] parse error at line 1, column 3: syntax error ..." without
// the exception's name and position (the InputError gives the line).
std::string plain_message(std::string message) {
  if (message.rfind('[', 0) == 0 && message.find("] ") != std::string::npos) {
    message.erase(0, message.find("] ") + 2);
  }
  if (message.rfind("parse error", 0) == 0 && message.find(": ") != std::string::npos) {
    message.erase(0, message.find(": ") + 2);
  }
  return message;
}

// The line of byte `at` of `text` (1-based).
int line_of(const std::string& text, std::size_t at) {
  at = std::min(at, text.size());
  return 1 + static_cast<int>(
                 std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

// The offset of the first bracket nested deeper than limits::kMaxJsonDepth (outside strings), or
// npos: checked before the tree is built, whose size would follow the nesting.
std::size_t too_deep_at(const std::string& text) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limits::kMaxJsonDepth) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::string::npos;
}

}  // namespace

json read_json_file(const std::filesystem::path& file) {
  const std::string text = read_text_file(file);
  if (const std::size_t at = too_deep_at(text); at != std::string::npos) {
    throw InputError(file.string(), line_of(text, at), "",
                     "not valid JSON: nested deeper than the limit of " +
                         std::to_string(limits::kMaxJsonDepth) + " levels");
  }
  json root;
  PositionedBuilder builder(root);
  if (json::sax_parse(text, &builder) && !builder.failed()) return root;
  throw InputError(file.string(), line_of(text, builder.position()), "",
                   "not valid JSON: " + plain_message(builder.message()));
}

}  // namespace omni3d
