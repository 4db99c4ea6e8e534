#include "bodynav/common/config_reader.h"

#include <gtest/gtest.h>

using bodynav::config::ConfigError;
using bodynav::config::Reader;

namespace {

std::string errorOf(const std::string& yaml, void (*read)(Reader&)) {
  try {
    auto r = Reader::fromString(yaml, "t.yaml");
    read(r);
    r.finish();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ConfigReader, ReadsValuesAndDefaults) {
  auto r = Reader::fromString("a: 3\nb: {c: true, d: hello}\nlist: [1, 2]\n", "t.yaml");
  EXPECT_EQ(r.integer("a", 0, 10), 3);
  auto b = r.child("b");
  EXPECT_TRUE(b.boolean("c"));
  EXPECT_EQ(b.string("d"), "hello");
  EXPECT_DOUBLE_EQ(r.number("missing", 0, 1, 0.5), 0.5);
  auto l = r.numbers("list", 2, 0, 5);
  EXPECT_EQ(l[1], 2);
  EXPECT_NO_THROW(r.finish());
}

TEST(ConfigReader, UnknownKeyNamesFileLineAndKey) {
  const auto e = errorOf("a: 1\nb:\n  c: 2\n  typo: 3\n", [](Reader& r) {
    r.integer("a", 0, 5);
    r.child("b").integer("c", 0, 5);
  });
  EXPECT_EQ(e, "t.yaml:4: b.typo: unknown key (known here: c)");
}

TEST(ConfigReader, WrongTypeIsAnError) {
  const auto e = errorOf("rate: fast\n", [](Reader& r) { r.number("rate", 1, 30); });
  EXPECT_EQ(e, "t.yaml:1: rate: 'fast' is not a number (expected a number in [1, 30])");
  const auto e2 = errorOf("n: 2.5\n", [](Reader& r) { r.integer("n", 0, 9); });
  EXPECT_NE(e2.find("t.yaml:1: n: '2.5' is not an integer"), std::string::npos) << e2;
  const auto e3 = errorOf("b: maybe\n", [](Reader& r) { r.boolean("b"); });
  EXPECT_NE(e3.find("t.yaml:1: b: 'maybe' is not a boolean"), std::string::npos) << e3;
  const auto e4 = errorOf("s: [1]\n", [](Reader& r) { r.string("s"); });
  EXPECT_NE(e4.find("s: a list is not a string"), std::string::npos) << e4;
}

TEST(ConfigReader, OutOfRangeNamesTheRange) {
  const auto e = errorOf("x: 1\ncam:\n  - {hfov_deg: 250}\n", [](Reader& r) {
    r.integer("x", 0, 5);
    for (auto& c : r.sequence("cam")) c.number("hfov_deg", 20, 200);
  });
  EXPECT_EQ(e, "t.yaml:3: cam[0].hfov_deg: 250 is out of range [20, 200]");
}

TEST(ConfigReader, MissingRequiredKey) {
  const auto e = errorOf("other: 1\n", [](Reader& r) {
    r.integer("other", 0, 5);
    r.integer("motors", 2, 64);
  });
  EXPECT_NE(e.find("motors: missing (an integer in [2, 64] is required)"), std::string::npos) << e;
}

TEST(ConfigReader, ChoiceListsAllowedValues) {
  const auto e = errorOf("type: surf\n", [](Reader& r) { r.choice("type", {"orb", "sift"}); });
  EXPECT_EQ(e, "t.yaml:1: type: 'surf' is not one of: orb, sift");
}

TEST(ConfigReader, SyntaxErrorHasLine) {
  try {
    Reader::fromString("a: 1\nb: [1, 2\nc: 3\n", "t.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("YAML syntax error"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("t.yaml:", 0), 0u);
  }
}

TEST(ConfigReader, MissingFile) {
  EXPECT_THROW(Reader::fromFile("/nonexistent/x.yaml"), ConfigError);
}

TEST(ConfigReader, ListLengthAndElementRange) {
  const auto e = errorOf("p: [1, 2, 3]\n", [](Reader& r) { r.numbers("p", 2, 0, 9); });
  EXPECT_NE(e.find("is not a list of 2 numbers"), std::string::npos) << e;
  const auto e2 = errorOf("p: [1, 20]\n", [](Reader& r) { r.numbers("p", 2, 0, 9); });
  EXPECT_NE(e2.find("element 1 = 20 is out of range [0, 9]"), std::string::npos) << e2;
}
