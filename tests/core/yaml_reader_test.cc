#include "core/yaml_reader.h"

#include <gtest/gtest.h>

namespace alphred {
namespace {

YamlMap Parse(const std::string& text) { return YamlMap(YAML::Load(text), "f.yaml", ""); }

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(YamlMap, ReadsTypedValues) {
  YamlMap m = Parse("a: 1.5\nb: 3\nc: true\nd: hi\ne: [1, 2, 3]\nf: {g: 2}\n");
  EXPECT_DOUBLE_EQ(m.RequiredDouble("a"), 1.5);
  EXPECT_EQ(m.Int("b", 0), 3);
  EXPECT_TRUE(m.Bool("c", false));
  EXPECT_EQ(m.String("d", ""), "hi");
  auto e = m.Doubles<3>("e", {0, 0, 0});
  EXPECT_DOUBLE_EQ(e[2], 3.0);
  auto f = m.Map("f");
  ASSERT_TRUE(f.has_value());
  EXPECT_DOUBLE_EQ(f->RequiredDouble("g"), 2.0);
  f->Finish();
  EXPECT_NO_THROW(m.Finish());
}

TEST(YamlMap, UnknownKeyIsNamed) {
  YamlMap m = Parse("durration_s: 1\n");
  EXPECT_DOUBLE_EQ(m.Double("duration_s", 4.0), 4.0);
  EXPECT_EQ(ErrorOf([&] { m.Finish(); }), "f.yaml: durration_s: unknown key");
}

TEST(YamlMap, WrongTypeIsNamedWithPath) {
  YamlMap m = Parse("mpc: {horizon: ten}\n");
  auto mpc = m.Map("mpc");
  EXPECT_EQ(ErrorOf([&] { mpc->RequiredInt("horizon"); }),
            "f.yaml: mpc.horizon: expected an integer, got 'ten'");
}

TEST(YamlMap, ChoiceListsAllowedValues) {
  YamlMap m = Parse("gait: gallop\n");
  EXPECT_EQ(ErrorOf([&] { m.Choice("gait", {"walk", "trot"}, "trot"); }),
            "f.yaml: gait: unknown value 'gallop' (expected walk | trot)");
}

// Found by tests/runtime/scenario_fuzz_test.cc: `gait: {name: !foo stand}` ran as the stand
// gait. A word or string is plain, quoted or !!str; any other tag is a mistake to report.
TEST(YamlMap, ATaggedWordIsNotAString) {
  YamlMap m = Parse("a: !foo trot\nb: !!int trot\nc: !!str trot\nd: 'trot'\ne: [x, !foo y]\n");
  EXPECT_EQ(ErrorOf([&] { m.Choice("a", {"walk", "trot"}, "walk"); }),
            "f.yaml: a: expected a string, got 'trot' tagged !foo");
  EXPECT_EQ(ErrorOf([&] { m.String("b", ""); }),
            "f.yaml: b: expected a string, got 'trot' tagged tag:yaml.org,2002:int");
  EXPECT_EQ(m.String("c", ""), "trot");
  EXPECT_EQ(m.String("d", ""), "trot");
  EXPECT_EQ(ErrorOf([&] { m.StringList("e", 2); }), "f.yaml: e: expected a list of strings, got 'y' tagged !foo in it");
}

TEST(YamlMap, WrongListLength) {
  YamlMap m = Parse("p: [1, 2]\n");
  EXPECT_EQ(ErrorOf([&] { m.Doubles<3>("p", {0, 0, 0}); }), "f.yaml: p: expected 3 numbers, got 2");
}

TEST(YamlMap, MapListItemsCarryIndex) {
  YamlMap m = Parse("cmds: [{t: 0}, {t: x}]\n");
  auto list = m.MapList("cmds");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(ErrorOf([&] { list[1].RequiredDouble("t"); }),
            "f.yaml: cmds[1].t: expected a number, got 'x'");
}

TEST(YamlMap, DuplicateKeyIsAnError) {
  EXPECT_EQ(ErrorOf([] { Parse("a: 1\nb: 2\na: 3\n"); }), "f.yaml: a: duplicate key");
}

TEST(YamlMap, EmptyValueIsAnErrorNotTheDefault) {
  YamlMap m = Parse("duration_s:\n");
  EXPECT_EQ(ErrorOf([&] { m.Double("duration_s", 5.0); }),
            "f.yaml: duration_s: no value given (write a value or remove the key)");
}

TEST(YamlMap, RangeCheck) {
  YamlMap m = Parse("d: -1\n");
  double d = m.RequiredDouble("d");
  EXPECT_EQ(ErrorOf([&] { m.CheckPositive("d", d); }), "f.yaml: d: must be positive, got -1");
}

}  // namespace
}  // namespace alphred
