// `myofem info`'s JSON writer: its text read back by an independent parser
// (Python's json module) as the values that went in, strings with every
// character JSON must escape, numbers as printf's %.12g, null where JSON
// has no number, and the two layouts exactly.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include "io/json_value.hpp"

namespace {

namespace fs = std::filesystem;
using myofem::io::json_string;
using myofem::io::JsonValue;

bool have_python() { return std::system("/usr/bin/python3 -c 'import json' >/dev/null 2>&1") == 0; }

/// `json` parsed by Python and written back by it (sorted keys, ASCII escapes, repr of floats).
std::string python_reading(const std::string& json) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("myofem_json_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  { std::ofstream(dir / "in.json", std::ios::binary) << json; }
  const std::string command = "/usr/bin/python3 -c 'import json,sys; v=json.load(open(sys.argv[1],encoding=\"utf-8\"));"
                              " open(sys.argv[2],\"w\").write(json.dumps(v,sort_keys=True,ensure_ascii=True))' " +
                              (dir / "in.json").string() + " " + (dir / "out.json").string();
  const int status = std::system(command.c_str());
  std::ifstream in(dir / "out.json");
  std::ostringstream text;
  text << in.rdbuf();
  fs::remove_all(dir);
  return status == 0 ? text.str() : "python could not parse: " + json;
}

TEST(JsonValue, AnIndependentParserReadsBackWhatWentIn) {
  if (!have_python()) GTEST_SKIP() << "python3 is not installed";
  JsonValue scene = JsonValue::object(JsonValue::Layout::one_member_per_line);
  scene.add("nodes", 56).add("mass", 0.25).add("name", "biceps \"long head\"\\ left");
  JsonValue colliders = JsonValue::array(JsonValue::Layout::one_member_per_line);
  colliders.push(JsonValue::object().add("name", "floor").add("stiffness", 1e6));
  colliders.push(JsonValue::array().push(1).push(-2.5).push(3));
  scene.add("colliders", std::move(colliders));
  scene.add("empty", JsonValue::array());
  EXPECT_EQ(python_reading(scene.text()),
            "{\"colliders\": [{\"name\": \"floor\", \"stiffness\": 1000000}, [1, -2.5, 3]], \"empty\": [], "
            "\"mass\": 0.25, \"name\": \"biceps \\\"long head\\\"\\\\ left\", \"nodes\": 56}");
}

TEST(JsonValue, EveryControlCharacterIsEscapedAndUtf8PassesThrough) {
  if (!have_python()) GTEST_SKIP() << "python3 is not installed";
  std::string text;
  for (int c = 1; c < 0x20; ++c) text += static_cast<char>(c);
  text += "\"\\/\x7f";
  text += "\xc2\xb5m";  // micro sign, UTF-8
  const std::string literal = json_string(text);
  for (char c : literal) EXPECT_GE(static_cast<unsigned char>(c), 0x20u) << "a raw control character in " << literal;
  // Python's reading, escaped back to ASCII: the same characters
  std::string expected = "\"";
  for (int c = 1; c < 0x20; ++c) {
    switch (c) {
      case '\b': expected += "\\b"; break;
      case '\t': expected += "\\t"; break;
      case '\n': expected += "\\n"; break;
      case '\f': expected += "\\f"; break;
      case '\r': expected += "\\r"; break;
      default: {
        char escape[8];
        std::snprintf(escape, sizeof escape, "\\u%04x", c);
        expected += escape;
      }
    }
  }
  expected += "\\\"\\\\/\\u007f\\u00b5m\"";
  EXPECT_EQ(python_reading(literal), expected);
}

TEST(JsonValue, NumbersArePrintfsTwelveDigitsAndNullWhereNotFinite) {
  char expected[64];
  for (double value : {0.1 + 0.2, 1.0 / 3.0, -2.77e5, 1e-8, 6.02214076e23}) {
    std::snprintf(expected, sizeof expected, "%.12g", value);
    EXPECT_EQ(JsonValue(value).text(), expected);
  }
  EXPECT_EQ(JsonValue(std::numeric_limits<double>::quiet_NaN()).text(), "null");
  EXPECT_EQ(JsonValue(-std::numeric_limits<double>::infinity()).text(), "null");
  EXPECT_EQ(JsonValue(std::int64_t{1} << 40).text(), "1099511627776");
}

TEST(JsonValue, TheTwoLayoutsExactly) {
  JsonValue inner = JsonValue::object();
  inner.add("a", 1).add("b", JsonValue::array().push(2).push(3));
  EXPECT_EQ(inner.text(), "{\"a\": 1, \"b\": [2, 3]}");
  JsonValue outer = JsonValue::object(JsonValue::Layout::one_member_per_line);
  JsonValue list = JsonValue::array(JsonValue::Layout::one_member_per_line);
  list.push(JsonValue::object().add("name", "floor"));
  outer.add("nodes", 56).add("colliders", std::move(list)).add("none", JsonValue::object(JsonValue::Layout::one_member_per_line));
  EXPECT_EQ(outer.text(),
            "{\n  \"nodes\": 56,\n  \"colliders\": [\n    {\"name\": \"floor\"}\n  ],\n  \"none\": {}\n}");
}

TEST(JsonValue, MembersOnlyInObjectsAndElementsOnlyInArrays) {
  JsonValue array = JsonValue::array();
  EXPECT_THROW(array.add("a", 1), std::logic_error);
  JsonValue object = JsonValue::object();
  EXPECT_THROW(object.push(1), std::logic_error);
  JsonValue scalar(1.0);
  EXPECT_THROW(scalar.push(1), std::logic_error);
}

}  // namespace
