#include "hector/io/json_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "hector/common/error.h"

namespace hector::io {
namespace {

TEST(JsonWriterTest, NestedDocumentCompact) {
  JsonWriter json(0);
  json.BeginObject();
  json.Key("scenario").Value("walk");
  json.Key("passed").Value(true);
  json.Key("ticks").Value(15000);
  json.Key("speed").Value(0.597);
  json.Key("xy").BeginArray().Value(0.1).Value(-2).EndArray();
  json.Key("checks").BeginObject().Key("fell").Value(false).EndObject();
  json.Key("empty").BeginObject().EndObject();
  json.Key("none").Null();
  json.Key("list").BeginArray().BeginObject().Key("a").Value(1).EndObject().EndArray();
  json.EndObject();
  EXPECT_EQ(json.str(),
            R"({"scenario":"walk","passed":true,"ticks":15000,"speed":0.597,"xy":[0.1,-2],)"
            R"("checks":{"fell":false},"empty":{},"none":null,"list":[{"a":1}]})");
}

TEST(JsonWriterTest, PrettyLayout) {
  JsonWriter json;
  json.BeginObject();
  json.Key("a").Value(1);
  json.Key("v").BeginArray().Value(1.5).Value(2.5).EndArray();
  json.Key("o").BeginObject().Key("b").Value("x").EndObject();
  json.EndObject();
  EXPECT_EQ(json.str(), "{\n  \"a\": 1,\n  \"v\": [1.5, 2.5],\n  \"o\": {\n    \"b\": \"x\"\n  }\n}");
}

TEST(JsonWriterTest, Escaping) {
  EXPECT_EQ(JsonWriter::Quote("plain"), "\"plain\"");
  EXPECT_EQ(JsonWriter::Quote("a\"b\\c"), R"("a\"b\\c")");
  EXPECT_EQ(JsonWriter::Quote("l1\nl2\tx\r\b\f"), R"("l1\nl2\tx\r\b\f")");
  EXPECT_EQ(JsonWriter::Quote(std::string("\x01\x1f\x7f", 3)), R"("\u0001\u001f\u007f")");
  EXPECT_EQ(JsonWriter::Quote(std::string("nul\0x", 5)), R"("nul\u0000x")");
  EXPECT_EQ(JsonWriter::Quote("/"), "\"/\"");
  // valid UTF-8 passes through, invalid bytes become U+FFFD
  EXPECT_EQ(JsonWriter::Quote("\xc2\xb0 \xe2\x82\xac \xf0\x9f\x98\x80"),
            "\"\xc2\xb0 \xe2\x82\xac \xf0\x9f\x98\x80\"");
  EXPECT_EQ(JsonWriter::Quote("a\xff" "b"), "\"a\xef\xbf\xbd" "b\"");
  EXPECT_EQ(JsonWriter::Quote("\xc0\xaf"), "\"\xef\xbf\xbd\xef\xbf\xbd\"");  // overlong
  EXPECT_EQ(JsonWriter::Quote("\xe2\x82"), "\"\xef\xbf\xbd\xef\xbf\xbd\"");  // truncated
  // keys are escaped too
  JsonWriter json(0);
  json.BeginObject().Key("k\"ey").Value("v\\").EndObject();
  EXPECT_EQ(json.str(), R"({"k\"ey":"v\\"})");
}

TEST(JsonWriterTest, NonFiniteNumbersAreNull) {
  JsonWriter json(0);
  json.BeginArray()
      .Value(std::numeric_limits<double>::quiet_NaN())
      .Value(std::numeric_limits<double>::infinity())
      .Value(-std::numeric_limits<double>::infinity())
      .Value(1e300)
      .Value(0.1 + 0.2)
      .EndArray();
  EXPECT_EQ(json.str(), "[null,null,null,1e+300,0.30000000000000004]");
  const double values[] = {1.0, std::numeric_limits<double>::quiet_NaN()};
  JsonWriter array(0);
  array.Value(std::span<const double>(values));
  EXPECT_EQ(array.str(), "[1,null]");
}

TEST(JsonWriterTest, MisuseIsABug) {
  JsonWriter a;
  a.BeginObject();
  EXPECT_THROW(a.Value(1.0), InvariantError);  // value without key
  JsonWriter b;
  b.BeginArray();
  EXPECT_THROW(b.Key("x"), InvariantError);  // key in array
  EXPECT_THROW(b.EndObject(), InvariantError);
  EXPECT_THROW(static_cast<void>(b.str()), InvariantError);  // unclosed
}

TEST(JsonWriterTest, WriteFile) {
  const std::string path = ::testing::TempDir() + "/hector_json_test.json";
  JsonWriter json(0);
  json.BeginObject().Key("x").Value(1).EndObject();
  json.WriteFile(path);
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "{\"x\":1}\n");
  std::remove(path.c_str());
  EXPECT_THROW(json.WriteFile("/nonexistent/dir/m.json"), ConfigError);
}

}  // namespace
}  // namespace hector::io
