// io/enum_names.h: one table read both ways; a name not in it is an error that lists the names
// in the table's order, from a string (std::invalid_argument) and from YAML (InputError with the
// file, line and key, ConfigNode::as_choice's text).
#include "omni3d/io/enum_names.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "input_error_of.h"

namespace omni3d {
namespace {

enum class Colour { kRed, kGreen, kBlue };

const EnumNames<Colour>& colour_names() {
  static const EnumNames<Colour> names{
      {Colour::kRed, "red"}, {Colour::kGreen, "green"}, {Colour::kBlue, "blue"}};
  return names;
}

TEST(EnumNames, ReadBothWays) {
  for (Colour c : {Colour::kRed, Colour::kGreen, Colour::kBlue}) {
    EXPECT_EQ(colour_names().parse(colour_names().name(c), "colour"), c);
  }
  EXPECT_EQ(colour_names().name(Colour::kGreen), "green");
  EXPECT_EQ(colour_names().name(static_cast<Colour>(7)), "?");
  EXPECT_EQ(colour_names().find("blue"), Colour::kBlue);
  EXPECT_FALSE(colour_names().find("Blue").has_value());
  EXPECT_EQ(colour_names().names(), (std::vector<std::string>{"red", "green", "blue"}));
}

TEST(EnumNames, UnknownNameListsTheNames) {
  try {
    colour_names().parse("mauve", "colour");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown colour 'mauve' (expected one of: red, green, blue)");
  }
}

TEST(EnumNames, YamlNamesFileLineAndKey) {
  const ConfigNode root = ConfigNode::parse("a: 1\ncolour: green\nother: mauve\n", "c.yaml");
  EXPECT_EQ(colour_names().parse(root.at("colour")), Colour::kGreen);
  const std::string message =
      testing::input_error_of([&] { colour_names().parse(root.at("other")); });
  EXPECT_NE(message.find("c.yaml:3"), std::string::npos) << message;
  EXPECT_NE(message.find("other: unknown value 'mauve' (expected one of: red, green, blue)"),
            std::string::npos)
      << message;
}

}  // namespace
}  // namespace omni3d
