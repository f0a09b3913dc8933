#include "common/json_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"

namespace asl {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(JsonReaderTest, ReadsValuesAndDefaults) {
  const nlohmann::json json = ParseJsonText(R"({"a": 1.5, "n": 3, "s": "x", "v": [1, 2]})", "t");
  JsonObject object(json, "t.json", "");
  EXPECT_DOUBLE_EQ(object.Number("a"), 1.5);
  EXPECT_EQ(object.Integer("n"), 3);
  EXPECT_EQ(object.String("s"), "x");
  EXPECT_EQ(object.Numbers("v", 2), (std::vector<double>{1, 2}));
  EXPECT_DOUBLE_EQ(object.Number("missing", 7.0), 7.0);
  EXPECT_NO_THROW(object.Finish());
}

TEST(JsonReaderTest, UnknownKeyIsAnErrorNamingTheKey) {
  const nlohmann::json json = ParseJsonText(R"({"a": 1, "tpyo": 2})", "t");
  JsonObject object(json, "t.json", "robot");
  object.Number("a");
  EXPECT_THAT([&] { object.Finish(); },
              ThrowsMessage<InputError>(HasSubstr("t.json: robot.tpyo: unknown key")));
}

TEST(JsonReaderTest, WrongTypesNameThePath) {
  const nlohmann::json json = ParseJsonText(R"({"list": [1, "two"]})", "t");
  JsonObject object(json, "t.json", "");
  EXPECT_THAT([&] { object.Numbers("list"); },
              ThrowsMessage<InputError>(HasSubstr("t.json: list[1]: must be a number")));
  EXPECT_THAT([&] { object.Numbers("list", 3); },
              ThrowsMessage<InputError>(HasSubstr("must have exactly 3 numbers")));
  EXPECT_THAT([&] { object.Number("absent"); },
              ThrowsMessage<InputError>(HasSubstr("absent: missing required key")));
}

TEST(JsonReaderTest, SyntaxErrorsGiveLineAndColumn) {
  EXPECT_THAT([] { ParseJsonText("{\n  \"a\": 1,\n  oops\n}", "bad.json"); },
              ThrowsMessage<InputError>(HasSubstr("bad.json: line 3")));
}

}  // namespace
}  // namespace asl
