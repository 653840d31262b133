// text::json_text, the one JSON dump every name from the user's disk goes through.
#include <gtest/gtest.h>

#include <string>

#include "text/json_text.hpp"

namespace mocapkf {
namespace {

TEST(JsonText, ReplacesEachInvalidByteByUFFFDWhereThePlainDumpThrows) {
  const nlohmann::json value{{"path", std::string("bad\xff\xfe.bvh")}};
  EXPECT_THROW((void)value.dump(), nlohmann::json::type_error);
  EXPECT_EQ(text::json_text(value), "{\"path\":\"bad\xEF\xBF\xBD\xEF\xBF\xBD.bvh\"}");
  // A cut multi-byte sequence too: the lead byte of "é" without its continuation.
  EXPECT_EQ(text::json_text(nlohmann::json(std::string("caf\xc3"))), "\"caf\xEF\xBF\xBD\"");
  const nlohmann::ordered_json ordered{{"z", std::string("\xff")}, {"a", 1}};
  EXPECT_EQ(text::json_text(ordered), "{\"z\":\"\xEF\xBF\xBD\",\"a\":1}");
}

TEST(JsonText, KeepsValidUtf8AndTheDumpOfEverythingElse) {
  const nlohmann::json value{{"name", "Müller 走る.bvh"}, {"esc", "\x1b[31m"}, {"n", 1.5}, {"list", {1, 2}}};
  EXPECT_EQ(text::json_text(value), value.dump());
  EXPECT_EQ(text::json_text(value, 2), value.dump(2));
  EXPECT_EQ(text::json_text(value), "{\"esc\":\"\\u001b[31m\",\"list\":[1,2],\"n\":1.5,\"name\":\"Müller 走る.bvh\"}");
}

}  // namespace
}  // namespace mocapkf
