// JsonText (record/json_text.h): exact text for nesting, escapes, non-finite numbers, and
// numbers that read back as the same double.
#include "record/json_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>

namespace alphred::record {
namespace {

TEST(JsonText, NestingAndSeparators) {
  JsonText j;
  j.BeginObject().Field("a", 1.5).Key("b").BeginArray().Int(1).Int(-2).BeginObject().EndObject().EndArray();
  j.FieldBool("c", true).FieldString("d", "q\"\\\n").Xyz("p", 0, -0.25, 3).EndObject();
  EXPECT_EQ(j.str(), R"({"a":1.5,"b":[1,-2,{}],"c":true,"d":"q\"\\\u000a","p":{"x":0,"y":-0.25,"z":3}})");
  j.clear();
  j.BeginArray().Number(std::nan("")).Number(std::numeric_limits<double>::infinity()).EndArray();
  EXPECT_EQ(j.str(), "[null,null]");
}

TEST(JsonText, NumbersReadBackExactly) {
  for (const double v : {0.1, 1.0 / 3.0, -2.718281828459045, 1e-300, 6.02214076e23, 0.30000000000000004}) {
    JsonText j;
    j.Number(v);
    EXPECT_EQ(std::strtod(j.str().c_str(), nullptr), v) << j.str();
  }
}

}  // namespace
}  // namespace alphred::record
