#include "airground/core/yaml_reader.h"

#include <string>

#include <gtest/gtest.h>

namespace airground {
namespace {

// The error of reading `text` with `read`, which must fail: one line, naming the source.
template <class F>
std::string errorOf(const std::string& text, F&& read) {
  Result<YamlDocument> document = YamlDocument::parse(text, "f.yaml");
  std::string message;
  if (!document) {
    message = document.error().message;
  } else {
    const Result<int> r = readYaml<int>([&]() -> int {
      YamlMap top(document->root());
      read(top);
      return 0;
    });
    EXPECT_FALSE(r.ok());
    if (r.ok()) return "";
    message = r.error().message;
  }
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_EQ(message.rfind("f.yaml", 0), 0u) << message;
  return message;
}

std::string parseError(const std::string& text) {
  return errorOf(text, [](YamlMap&) { ADD_FAILURE() << "parsed"; });
}

TEST(YamlReader, ReadsEachKind) {
  auto document = YamlDocument::parse("a: 1.5\nb: -3\nc: true\nd: text\ne: [1, 2]\nf: {g: 4}\nseed: 18446744073709551615\n", "f.yaml");
  ASSERT_TRUE(document.ok()) << document.error().message;
  const Result<int> r = readYaml<int>([&]() -> int {
    YamlMap top(document->root());
    EXPECT_DOUBLE_EQ(top.number("a", 0, 2), 1.5);
    EXPECT_EQ(top.integer("b", -5, 5), -3);
    EXPECT_TRUE(top.boolean("c"));
    EXPECT_EQ(top.string("d"), "text");
    EXPECT_EQ(top.get("e").numbers(2), (std::vector<double>{1, 2}));
    YamlMap f = top.map("f");
    EXPECT_EQ(f.integer("g", 0, 10), 4);
    f.finish();
    EXPECT_EQ(top.get("seed").unsignedInteger(), 18446744073709551615ull);
    EXPECT_DOUBLE_EQ(top.number("absent", 0, 1, 0.25), 0.25);
    top.finish();
    return 0;
  });
  EXPECT_TRUE(r.ok()) << r.error().message;
}

TEST(YamlReader, RefusesAWrongKindNamingTheFieldAndItsLine) {
  EXPECT_EQ(errorOf("a: 1\nwidth: wide\n", [](YamlMap& m) { m.integer("width", 0, 10); }),
            "f.yaml:2: field 'width' must be an integer, got 'wide'");
  EXPECT_EQ(errorOf("a: [1]\n", [](YamlMap& m) { m.number("a", 0, 1); }), "f.yaml:1: field 'a' must be a number, got a list");
}

TEST(YamlReader, RefusesAValueOutsideItsRangeNamingTheRange) {
  EXPECT_EQ(errorOf("m:\n  rate: 1e-12\n", [](YamlMap& m) { m.map("m").number("rate", 0.01, 1000); }),
            "f.yaml:2: field 'm.rate' must be in [0.01, 1000], got '1e-12'");
  EXPECT_EQ(errorOf("n: 2000000000\n", [](YamlMap& m) { m.integer("n", 1, 10000); }),
            "f.yaml:1: field 'n' must be an integer in [1, 10000], got '2000000000'");
  EXPECT_NE(errorOf("n: 99999999999999999999999\n", [](YamlMap& m) { m.integer("n", 1, 10); }).find("must be an integer in"),
            std::string::npos);
}

TEST(YamlReader, RefusesNanAndInfinities) {
  for (const char* v : {".nan", "nan", ".inf", "-.Inf", "1e999", "inf"}) {
    const std::string e = errorOf(std::string("px: ") + v + "\n", [](YamlMap& m) { m.get("px").number(); });
    EXPECT_NE(e.find("field 'px' must be a finite number"), std::string::npos) << v << ": " << e;
  }
  const std::string hex = errorOf("px: 0x10\n", [](YamlMap& m) { m.get("px").number(); });
  EXPECT_NE(hex.find("must be a number"), std::string::npos) << hex;
}

// yaml-cpp 0.7's LoadAll never returns on this text (found by fuzzing a ViSP camera XML):
// its parser yields one more empty document each call, until memory runs out.
TEST(YamlReader, AMalformedDirectiveIsAnErrorNotAnEndlessRead) {
  static const char bytes[] =
      "\x25\x59\x41\x4d\x4c\x3c\x3f\x78\x6d\x6c\x01\x00\x00\x00\x00\x00\x00\x00\x20\x76\x65\x72\x3f\x73"
      "\x69\x6f\x6e\x3d\xa8\xa8\xa8\x77\x6e\x22\x22\x22\x22\x22\x22\x22\x22\x22\x22\x22\x22\x22\x22\x22"
      "\x22\x67\x29\x65\x5f\x77\x69\x64\x74\x68\x3e\x6f\x6f\x74\x3e\x0a\x20\x20\x2c";
  const std::string text(bytes, sizeof bytes - 1);
  const std::string message = parseError(text);
  EXPECT_NE(message.find("YAML documents"), std::string::npos) << message;
}

TEST(YamlReader, ManyDocumentsAreCountedAgainstTheLimit) {
  std::string text;
  for (int i = 0; i < 70; ++i) text += "---\na" + std::to_string(i) + ": 1\n";
  YamlLimits merge;
  merge.merge_documents = true;
  const Result<YamlDocument> many = YamlDocument::parse(text, "f.yaml", merge);
  ASSERT_FALSE(many.ok());
  EXPECT_NE(many.error().message.find("more than 64 YAML documents"), std::string::npos) << many.error().message;
  merge.max_documents = 100;
  EXPECT_TRUE(YamlDocument::parse(text, "f.yaml", merge).ok());
}

TEST(YamlReader, RefusesADuplicatedKeyNamingBothLines) {  // F21
  EXPECT_EQ(parseError("seed: 1\nmission:\n  time_limit: 3\nseed: 2\n"),
            "f.yaml:4: field 'seed' is given twice (first on line 1)");
  EXPECT_EQ(parseError("a:\n  - {b: 1, b: 2}\n"), "f.yaml:2: field 'a[0].b' is given twice (first on line 2)");
}

TEST(YamlReader, RefusesASecondDocument) {
  EXPECT_EQ(parseError("a: 1\n---\nb: 2\n"), "f.yaml:3: a second YAML document (after '---'); a file holds one");
}

TEST(YamlReader, MergesDocumentsWhenAskedAsOpenCvReadsThem) {  // FileStorage's APPEND adds a document
  YamlLimits opencv;
  opencv.merge_documents = true;
  auto document = YamlDocument::parse("%YAML:1.0\n---\na: 1\n...\n---\nb: 2\n", "f.yaml", opencv);
  ASSERT_TRUE(document.ok()) << document.error().message;
  const auto b = readYaml<long long>([&] {
    YamlMap top(document->root());
    return top.integer("a", 0, 5) + top.integer("b", 0, 5);
  });
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_EQ(*b, 3);
  const auto twice = YamlDocument::parse("a: 1\n---\na: 2\n", "f.yaml", opencv);
  ASSERT_FALSE(twice.ok());
  EXPECT_EQ(twice.error().message, "f.yaml:3: field 'a' is given twice (first on line 1)");
}

TEST(YamlReader, AcceptsOpenCvsDirectiveAndTags) {
  auto document = YamlDocument::parse("%YAML:1.0\n---\nK: !!opencv-matrix\n   rows: 1\n   cols: 2\n   dt: d\n   data: [ 1., 2.5e+02 ]\n", "f.yaml");
  ASSERT_TRUE(document.ok()) << document.error().message;
  const auto data = readYaml<std::vector<double>>([&] {
    YamlMap top(document->root());
    return top.map("K").get("data").numbers(2);
  });
  ASSERT_TRUE(data.ok()) << data.error().message;
  EXPECT_EQ(*data, (std::vector<double>{1.0, 250.0}));
}

TEST(YamlReader, RefusesAnEmptyKeyAtItsLine) {  // F24
  EXPECT_EQ(parseError("K:\n   rows: 3\n   : [ 1 ]\n"), "f.yaml:3: a key in 'K' is empty or not a name");
}

TEST(YamlReader, ReportsAKeyWithoutAValueAtItsOwnLine) {
  EXPECT_EQ(errorOf("camera:\nother: 1\n", [](YamlMap& m) { m.map("camera"); }),
            "f.yaml:1: field 'camera' must be a map, got nothing");
}

TEST(YamlReader, QuotesAMultiLineOrLongValueOnOneLine) {  // F22, F09
  EXPECT_EQ(errorOf("a: \"two\\nlines\"\n", [](YamlMap& m) { m.integer("a", 0, 1); }),
            "f.yaml:1: field 'a' must be an integer, got 'two\\nlines'");
  const std::string e = errorOf("a: " + std::string(100000, 'x') + "\n", [](YamlMap& m) { m.integer("a", 0, 1); });
  EXPECT_LT(e.size(), 200u) << e;
  EXPECT_NE(e.find("xxx...'"), std::string::npos) << e;
}

TEST(YamlReader, EscapesControlCharactersInKeysAndParserMessages) {  // FINDINGS L1, L4
  EXPECT_EQ(errorOf("a: 1\n\"b\\rc\": 2\n", [](YamlMap& m) {
              m.integer("a", 0, 5);
              m.finish();
            }),
            "f.yaml:2: field 'b\\rc' is not a known field");
  // yaml-cpp's "unknown escape character: " quotes the raw character after the backslash.
  const std::string e = parseError(std::string("a: \"\\") + '\x01' + "\"\n");
  EXPECT_NE(e.find("not valid YAML: unknown escape character: \\x01"), std::string::npos) << e;
  EXPECT_EQ(e.find('\x01'), std::string::npos) << e;
}

TEST(YamlReader, RefusesAStringLongerThanItsLimit) {
  const std::string e = errorOf("name: " + std::string(1000, 'n') + "\n", [](YamlMap& m) { m.string("name", 64); });
  EXPECT_EQ(e, "f.yaml:1: field 'name' must be at most 64 characters, got 1000");
}

TEST(YamlReader, RefusesUnknownAndMissingFields) {
  EXPECT_EQ(errorOf("a: 1\nb: 2\n", [](YamlMap& m) {
              m.integer("a", 0, 5);
              m.finish();
            }),
            "f.yaml:2: field 'b' is not a known field");
  EXPECT_EQ(errorOf("m:\n  a: 1\n", [](YamlMap& m) { m.map("m").get("z"); }), "f.yaml:2: field 'm.z' is missing");
}

TEST(YamlReader, RefusesDeepNestingBeforeParsing) {  // F02
  // The error names the line where the limit is passed.
  EXPECT_EQ(parseError("a: 1\n# [[[[\nb: " + std::string(100000, '[') + "\n"),
            "f.yaml:3: lists and maps nested deeper than 64 levels");
  std::string dashes;
  for (int i = 0; i < 100000; ++i) dashes += "- ";
  EXPECT_EQ(parseError(dashes + "x\n"), "f.yaml:1: lists and maps nested deeper than 64 levels");
  std::string indented;  // line i + 1 is i + 1 levels deep
  for (int i = 0; i < 100; ++i) indented += std::string(static_cast<std::size_t>(i), ' ') + "k" + std::to_string(i) + ":\n";
  EXPECT_EQ(parseError(indented), "f.yaml:65: lists and maps nested deeper than 64 levels");
  // A bracket list that opens on line 2 and nests deeper on line 4 (a quoted string with an
  // escaped line break on line 3 in between): named at line 4.
  const std::string flow = "a:\n  [\"x\\\n y\",\n" + std::string(70, '[') + "\n";
  EXPECT_EQ(parseError(flow), "f.yaml:4: lists and maps nested deeper than 64 levels");
  // Brackets in comments and quoted strings do not count.
  EXPECT_TRUE(YamlDocument::parse("a: '" + std::string(100, '[') + "' # " + std::string(100, '{') + "\n", "f.yaml").ok());
  int line = -1;
  EXPECT_EQ(yamlNestingDepth("a: {b: [1, [2]]}\nc:\n  d:\n    - - e\n", 100, &line), 4);
  EXPECT_EQ(line, 1);  // reached first on line 1 ({b: [1, [2]]}), again on line 4
  EXPECT_EQ(yamlNestingDepth("", 100, &line), 0);
  EXPECT_EQ(line, 0);
}

// Fuzzing found it (fuzz_world): an alias inside its own anchor makes yaml-cpp's tree a
// cycle, which the key check walked until the stack overflowed.
TEST(YamlReader, RefusesAnAliasInsideItsOwnAnchor) {
  const std::string e = parseError("a:\n  s: &x\n    t: *x\n");
  EXPECT_NE(e.find("f.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("an alias ('*') nests the tree deeper than 64 levels"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  // Aliases of aliases: each level doubles the tree (a "billion laughs").
  std::string laughs = "l0: &l0 [x, x]\n";
  for (int i = 1; i < 40; ++i)
    laughs += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [*l" + std::to_string(i - 1) + ", *l" +
              std::to_string(i - 1) + "]\n";
  EXPECT_EQ(parseError(laughs), "f.yaml: aliases ('*') expand the tree past its limit of nodes");
  // An alias that repeats a finished anchor is fine.
  EXPECT_TRUE(YamlDocument::parse("a: &p {x: 1}\nb: *p\n", "f.yaml").ok());
}

TEST(YamlReader, RefusesTextThatIsNotYamlAtItsLine) {
  const std::string e = parseError("a: 1\nb: [1\n");
  EXPECT_NE(e.find("not valid YAML"), std::string::npos) << e;
}

}  // namespace
}  // namespace airground
