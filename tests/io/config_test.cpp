// ConfigNode on hostile YAML: cycles, alias bombs, deep nesting, duplicate keys, a second
// document, a mapping used as a key. Each is an InputError naming the file and the line.
#include <gtest/gtest.h>

#include <string>

#include "omni3d/io/config.h"
#include "omni3d/io/limits.h"

namespace omni3d {
namespace {

// The error that parsing and reading every key of `text` gives ("" when none).
std::string error_of(const std::string& text) {
  try {
    const ConfigNode root = ConfigNode::parse(text, "bad.yaml");
    root.mark_all_used();
    root.check_all_used();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigYaml, SelfReferencingAliasIsAnErrorNotAStackOverflow) {
  const std::string message = error_of("quality: &q {rms_px: 1, self: *q}\n");
  EXPECT_NE(message.find("bad.yaml:1: quality.self: an alias to a node that contains it"),
            std::string::npos)
      << message;
}

TEST(ConfigYaml, IndirectCycleIsAnError) {
  const std::string message = error_of("a: &a\n  b:\n    - c: *a\n");
  EXPECT_NE(message.find("bad.yaml:3: a.b[0].c: an alias to a node that contains it"),
            std::string::npos)
      << message;
}

// Nine levels of ten aliases each: 10^9 nodes once expanded, in about 1 KB.
std::string billion_laughs(int levels) {
  std::string text = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= levels; ++i) {
    const std::string prev = "*l" + std::to_string(i - 1);
    text += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) text += (k ? ", " : "") + prev;
    text += "]\n";
  }
  return text;
}

TEST(ConfigYaml, AliasBombIsRefusedAtTheLineWhereItExceedsTheLimit) {
  const std::string message = error_of(billion_laughs(9));
  // Level k anchors 11111...1 (k + 2 ones) nodes; the aliases of levels 1-3 add 12330, and the
  // eighth alias of level 4 (11111 nodes each) passes 100000.
  EXPECT_NE(message.find("bad.yaml:5: l4[7]: aliases expand to more than 100000 nodes"),
            std::string::npos)
      << message;
}

TEST(ConfigYaml, AliasesWithinTheLimitExpand) {
  const ConfigNode root = ConfigNode::parse(billion_laughs(3), "ok.yaml");  // 10^4 nodes
  root.mark_all_used();
  root.check_all_used();
  EXPECT_EQ(root.at("l3").items()[9].items()[0].items()[0].items()[9].as_string(), "x");
}

TEST(ConfigYaml, NestingDeeperThanTheLimitNamesTheLine) {
  std::string text = "top:\n";
  for (int i = 0; i < 500; ++i) text += std::string(2 * i + 2, ' ') + "k:\n";
  const std::string message = error_of(text);
  EXPECT_NE(message.find("bad.yaml:65: "), std::string::npos) << message;
  EXPECT_NE(message.find("nested deeper than 64 levels"), std::string::npos) << message;
  // Flow style too, where yaml-cpp itself gave "bad file" with no line.
  const std::string flow = std::string(1000, '[') + std::string(1000, ']') + "\n";
  EXPECT_NE(error_of(flow).find("bad.yaml:1: "), std::string::npos) << error_of(flow);
}

TEST(ConfigYaml, NestingAtTheLimitIsAccepted) {
  std::string text;
  // The root mapping and 63 below it: 64 levels.
  for (int i = 0; i < limits::kMaxYamlDepth - 1; ++i) text += std::string(2 * i, ' ') + "k:\n";
  text += std::string(2 * (limits::kMaxYamlDepth - 1), ' ') + "v: 1\n";
  EXPECT_EQ(error_of(text), "");
}

TEST(ConfigYaml, DuplicateTopLevelKeyNamesBothLines) {
  EXPECT_EQ(error_of("seed: 3\nname: x\nseed: 4\n"),
            "bad.yaml:3: seed: duplicate key (first given at line 1)");
}

TEST(ConfigYaml, DuplicateNestedKeyInFlowStyle) {
  EXPECT_EQ(error_of("a:\n  b: {x: 1, x: 2}\n"),
            "bad.yaml:2: a.b.x: duplicate key (first given at line 2)");
}

TEST(ConfigYaml, SameKeyInDifferentMappingsIsFine) {
  EXPECT_EQ(error_of("a: {x: 1}\nb: {x: 2}\nc: [{x: 1}, {x: 2}]\n"), "");
}

TEST(ConfigYaml, SecondDocumentIsRefused) {
  EXPECT_EQ(error_of("seed: 3\n---\nseed: 4\n"),
            "bad.yaml:2: a second YAML document ('---'): one file holds one");
  EXPECT_EQ(error_of("---\nseed: 3\n...\n"), "");
}

// Found by the scenario fuzzer: yaml-cpp 0.7 returned an empty document forever on this input, so
// loading it hung.
TEST(ConfigYaml, ALeadingCommaIsAnErrorNotAHang) {
  EXPECT_NE(error_of(", d"), "");
  EXPECT_NE(error_of("a: 1\n, d\n"), "");
}

TEST(ConfigYaml, MappingUsedAsKeyNamesFileAndLine) {
  EXPECT_EQ(error_of("a: 1\n{b: 1}: 2\n"),
            "bad.yaml:2: a mapping or a sequence used as a key; keys must be plain strings");
  EXPECT_EQ(error_of("x:\n  ? [1, 2]\n  : 3\n"),
            "bad.yaml:2: x: a mapping or a sequence used as a key; keys must be plain strings");
}

TEST(ConfigYaml, AliasOrEmptyKeyIsRefused) {
  EXPECT_EQ(error_of("a: &k name\n*k : 2\n"), "bad.yaml:2: an alias used as a key");
  EXPECT_EQ(error_of("a: 1\n~: 2\n"), "bad.yaml:2: an empty or null key");
}

}  // namespace
}  // namespace omni3d
