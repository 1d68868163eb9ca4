// core/json.h: the strict layer on nlohmann-json. Each check compares against what the JSON
// text says, written out by hand here.
#include "core/json.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "core/config_error.h"

namespace alphred {
namespace {

// The ConfigError that `f` throws: its key and problem.
template <typename F>
ConfigError Thrown(F f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError";
  return ConfigError("", "", "");
}

TEST(Json, ParsesAndKeepsTheOrderOfMembers) {
  const Json j = ParseJson(R"({"b": 1, "a": [true, null, "x"], "c": {"d": -2.5e-3}})", "f.json");
  ASSERT_TRUE(j.is_object());
  std::string order;
  for (const auto& [key, value] : j.items()) order += key;
  EXPECT_EQ(order, "bac");
  EXPECT_EQ(j["a"][2].get<std::string>(), "x");
  EXPECT_DOUBLE_EQ(j["c"]["d"].get<double>(), -0.0025);
}

TEST(Json, DuplicateKeysAreRefusedAtAnyDepth) {
  EXPECT_EQ(Thrown([] { ParseJson(R"({"a": 1, "a": 2})", "f.json"); }).key(), "a");
  const ConfigError nested = Thrown([] { ParseJson(R"({"a": {"b": 1, "c": [{"d": 1, "d": 1}]}})", "f.json"); });
  EXPECT_EQ(nested.key(), "d");
  EXPECT_EQ(nested.problem(), "appears twice");
  EXPECT_EQ(nested.file(), "f.json");
  // The same key in two different objects is fine.
  EXPECT_NO_THROW(ParseJson(R"({"a": {"x": 1}, "b": {"x": 2}, "x": [{"x": 3}, {"x": 4}]})", "f.json"));
}

TEST(Json, BadSyntaxNamesTheFile) {
  for (const char* text : {"", "{", "{\"a\": }", "[1, 2,]", "{} {}", "{\"a\": 1} x", "nul", "{'a': 1}"}) {
    const ConfigError e = Thrown([&] { ParseJson(text, "f.json"); });
    EXPECT_EQ(e.file(), "f.json") << text;
    EXPECT_EQ(e.problem().rfind("not valid JSON: ", 0), 0u) << text << ": " << e.what();
  }
}

TEST(Json, NonFiniteNumbersAreWrittenAsNullAndReadAsNan) {
  const Json j = {{"inf", std::numeric_limits<double>::infinity()}, {"nan", std::nan("")}, {"one", 1.5}};
  EXPECT_EQ(j.dump(), R"({"inf":null,"nan":null,"one":1.5})");
  const Json back = ParseJson(j.dump(), "f.json");
  JsonObjectReader r(back, "f.json", "");
  EXPECT_TRUE(std::isnan(r.Number("inf")));
  EXPECT_TRUE(std::isnan(r.Number("nan")));
  EXPECT_EQ(r.Number("one"), 1.5);
  EXPECT_NO_THROW(r.Finish());
}

TEST(Json, ObjectReaderChecksTypesAndNamesThePath) {
  const Json j = ParseJson(R"({"n": 2, "f": 2.5, "b": true, "s": "x", "l": [1, 2, 3], "o": {}})", "f.json");
  auto read = [&](auto get) {
    return Thrown([&] {
      JsonObjectReader r(j, "f.json", "top");
      get(r);
    });
  };
  EXPECT_EQ(read([](JsonObjectReader& r) { r.Number("s"); }).problem(), "expected a number, got the string 'x'");
  EXPECT_EQ(read([](JsonObjectReader& r) { r.Int("f"); }).problem(), "expected an integer, got 2.5");
  EXPECT_EQ(read([](JsonObjectReader& r) { r.Bool("n"); }).problem(), "expected true or false, got 2");
  EXPECT_EQ(read([](JsonObjectReader& r) { r.String("b"); }).problem(), "expected a string, got true");
  EXPECT_EQ(read([](JsonObjectReader& r) { r.Array("o"); }).problem(), "expected a list, got an object");
  EXPECT_EQ(read([](JsonObjectReader& r) { r.Numbers("l", 2); }).problem(), "expected a list of 2 numbers, got 3 entries");
  EXPECT_EQ(read([](JsonObjectReader& r) { r.Get("missing"); }).key(), "top.missing");
  const ConfigError unknown = read([](JsonObjectReader& r) {
    r.Int("n");
    r.Number("f");
    r.Bool("b");
    r.String("s");
    r.Numbers("l", 3);
    r.Finish();   // "o" was not read
  });
  EXPECT_EQ(unknown.key(), "top.o");
  EXPECT_EQ(unknown.problem(), "unknown field");
  JsonObjectReader r(j, "f.json", "");
  EXPECT_EQ(r.Int("n"), 2);
  EXPECT_EQ(r.Number("f"), 2.5);
  EXPECT_TRUE(r.Bool("b"));
  EXPECT_EQ(r.String("s"), "x");
  EXPECT_EQ(r.Numbers("l", 3), (std::vector<double>{1, 2, 3}));
  const Json list = Json::array();
  EXPECT_EQ(Thrown([&] { JsonObjectReader(list, "f.json", "feet[1]"); }).key(), "feet[1]");
}

TEST(Json, MissingFileIsAConfigError) {
  EXPECT_EQ(Thrown([] { ReadJsonFile("/nonexistent/x.json"); }).problem(), "cannot open file");
}

}  // namespace
}  // namespace alphred
