#include "base/json_document.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace hashire {
namespace {

template <typename F>
std::string errorOf(F read) {
  try {
    read();
  } catch (const UserError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(JsonDocument, SyntaxErrorsNameLineAndColumnInCharacters) {
  // Columns count characters: the two Japanese ones before the mistake are two columns, not six.
  EXPECT_EQ(errorOf([] { JsonDocument("{\n \"走れ\": tru }", "a.json"); }),
            "a.json:2:11: invalid JSON: syntax error while parsing value - invalid literal");
  EXPECT_EQ(errorOf([] { JsonDocument("", "a.json"); }),
            "a.json:1:1: invalid JSON: syntax error while parsing value - unexpected end of input; expected '[', '{', or a literal");
}

TEST(JsonDocument, ValueErrorsPointAtTheValueAndMissingOnesAtTheirObject) {
  const JsonDocument doc("{\n  \"a\": [1, {\"b\": \"x\"}],\n  \"c\": {}\n}", "d.json");
  EXPECT_EQ(errorOf([&] { doc.number(doc.root()["a"][1]["b"], "a[1].b"); }), "d.json:2:18: a[1].b: expected a number, found a string");
  EXPECT_EQ(errorOf([&] { doc.fail("a[1]", "no"); }), "d.json:2:12: a[1]: no");
  JsonObject c(doc, doc.root()["c"], "c");
  EXPECT_EQ(errorOf([&] { c.required("radius"); }), "d.json:3:8: c.radius: missing required field");
  EXPECT_EQ(errorOf([&] { JsonObject(doc, doc.root()["a"], "a"); }), "d.json:2:8: a: expected an object, found an array");
}

TEST(JsonDocument, AKeyGivenTwiceIsRefusedAtTheSecond) {
  EXPECT_EQ(errorOf([] { JsonDocument(R"({"a": [{"r": 1, "r": 2}]})", "d.json"); }),
            "d.json:1:17: a[0].r: appears twice in the same object (JSON would keep the last silently)");
  // The same key in two objects is no repetition; escapes are decoded before comparing.
  EXPECT_EQ(errorOf([] { JsonDocument(R"({"a": {"r": 1}, "b": {"r": 2}})", "d.json"); }), "(no error)");
  EXPECT_NE(errorOf([] { JsonDocument(R"({"r": 1, "\u0072": 2})", "d.json"); }).find("r: appears twice"), std::string::npos);
}

TEST(JsonDocument, UnknownFieldsAreRefusedAtTheirKeyListingTheKnownOnes) {
  const JsonDocument doc(R"({"radius": 1, "colour": "red", "note": "x"})", "d.json");
  JsonObject o(doc, doc.root(), "");
  EXPECT_EQ(o.number("radius"), 1.0);
  std::string material = "skin";
  o.read("material", material);
  EXPECT_EQ(material, "skin");  // absent: the default stays
  o.allow({"note"});
  EXPECT_EQ(errorOf([&] { o.finish(); }), "d.json:1:15: colour: unknown field (expected one of: radius, material, note)");
}

TEST(JsonDocument, TypedReadsRefuseWhatDoesNotFit) {
  const JsonDocument doc(R"({"i": 2.5, "big": 18446744073709551615, "neg": -1, "t": true, "s": 3})", "d.json");
  const Json& r = doc.root();
  EXPECT_NE(errorOf([&] { doc.integer(r["i"], "i", 0, 10); }).find("i: expected a whole number from 0 to 10"), std::string::npos);
  EXPECT_NE(errorOf([&] { doc.integer(r["big"], "big", 0, 10); }).find("expected a whole number from 0 to 10"), std::string::npos);
  EXPECT_EQ(doc.unsignedInteger(r["big"], "big"), 18446744073709551615u);  // a seed keeps all 64 bits
  EXPECT_NE(errorOf([&] { doc.unsignedInteger(r["neg"], "neg"); }).find("expected a whole number >= 0"), std::string::npos);
  EXPECT_NE(errorOf([&] { doc.string(r["s"], "s"); }).find("expected a string, found a number"), std::string::npos);
  EXPECT_NE(errorOf([&] { doc.boolean(r["s"], "s"); }).find("expected true or false"), std::string::npos);
  EXPECT_TRUE(doc.boolean(r["t"], "t"));
  EXPECT_NE(errorOf([&] { doc.array(r["t"], "t"); }).find("expected an array, found true/false"), std::string::npos);
}

TEST(JsonDocument, DeepNestingIsAnErrorNotACrash) {
  const std::string deep = std::string(100'000, '[') + std::string(100'000, ']');
  EXPECT_NE(errorOf([&] { JsonDocument(deep, "d.json"); }).find("nested deeper than 512 levels"), std::string::npos);
  EXPECT_EQ(errorOf([] { JsonDocument(std::string(512, '[') + std::string(512, ']'), "d.json"); }), "(no error)");
  EXPECT_EQ(errorOf([] { JsonDocument(std::string(513, '[') + std::string(513, ']'), "d.json"); }), "d.json:1:513: nested deeper than 512 levels");
}

TEST(JsonDocument, AByteOrderMarkAndEveryLineEndingAreRead) {
  // nlohmann skips a BOM; the checks and the positions must too.
  EXPECT_EQ(errorOf([] { JsonDocument("\xEF\xBB\xBF{\"a\": 1, \"a\": 2}", "d.json"); }),
            "d.json:1:10: a: appears twice in the same object (JSON would keep the last silently)");
  for (const char* newline : {"\n", "\r\n", "\r"}) {
    const JsonDocument doc(fmt::format("{{{0} \"a\": 1,{0} \"b\": \"x\"{0}}}", newline), "d.json");
    EXPECT_EQ(errorOf([&] { doc.number(doc.root()["b"], "b"); }), "d.json:3:7: b: expected a number, found a string")
        << "newline " << int(newline[0]);
  }
}

TEST(JsonDocument, ANumberTooLargeIsFoundWhereItIsNotInAString) {
  EXPECT_EQ(errorOf([] { JsonDocument("{\"x\": \"1e999\",\n \"y\": [0, 1e999]}", "d.json"); }),
            "d.json:2:11: invalid JSON: number 1e999 is out of range");
}

TEST(JsonDocument, PositionsOfFieldsThatAreNotThereAreTheirNearestPart) {
  const JsonDocument doc("{\n \"a\": [{}, {\"b\": 1}]\n}", "d.json");
  EXPECT_EQ(doc.locate("a[1].b").line, 2);
  EXPECT_EQ(doc.locate("a[1].b").column, 18);
  EXPECT_EQ(doc.locate("a[1].c").column, 12);  // a[1] is there, c is not
  EXPECT_EQ(doc.locate("a[7]").column, 7);     // a is there, [7] is not
  EXPECT_EQ(doc.locate("z").column, 1);        // nothing of it: the document
}

}  // namespace
}  // namespace hashire
