#include "yaml_document.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace mdock::config {
namespace {

// The same tree yaml-cpp's own Load builds: kinds, scalars, order of keys and items.
::testing::AssertionResult SameTree(const YAML::Node& a, const YAML::Node& b,
                                    const std::string& path = "") {
  if (a.Type() != b.Type()) {
    return ::testing::AssertionFailure() << path << ": kind " << static_cast<int>(a.Type())
                                         << " vs " << static_cast<int>(b.Type());
  }
  if (a.IsScalar() && a.Scalar() != b.Scalar()) {
    return ::testing::AssertionFailure()
           << path << ": '" << a.Scalar() << "' vs '" << b.Scalar() << "'";
  }
  if (a.IsSequence() || a.IsMap()) {
    if (a.size() != b.size()) {
      return ::testing::AssertionFailure() << path << ": " << a.size() << " vs " << b.size();
    }
  }
  if (a.IsSequence()) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      auto r = SameTree(a[i], b[i], path + "[" + std::to_string(i) + "]");
      if (!r) return r;
    }
  }
  if (a.IsMap()) {
    auto ia = a.begin();
    auto ib = b.begin();
    for (; ia != a.end(); ++ia, ++ib) {
      if (ia->first.Scalar() != ib->first.Scalar()) {
        return ::testing::AssertionFailure()
               << path << ": key '" << ia->first.Scalar() << "' vs '" << ib->first.Scalar() << "'";
      }
      auto r = SameTree(ia->second, ib->second, path + "." + ia->first.Scalar());
      if (!r) return r;
    }
  }
  return ::testing::AssertionSuccess();
}

YAML::Node Parse(const std::string& text, std::string* error = nullptr,
                 std::vector<std::string>* repeated = nullptr) {
  std::string e;
  std::vector<std::string> r;
  YAML::Node n = ParseYamlText(text, error ? error : &e, repeated ? repeated : &r);
  return n;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(YamlDocument, BuildsTheTreeYamlCppsLoadBuilds) {
  std::vector<std::string> documents = {
      ReadFile(MDOCK_SOURCE_DIR "/config/world.yaml"),
      ReadFile(MDOCK_SOURCE_DIR "/config/paper.yaml"),
      ReadFile(MDOCK_SOURCE_DIR "/config/calibration.yaml"),
      ReadFile(MDOCK_SOURCE_DIR "/config/child-m7.yaml"),
      "",
      "# a comment only\n",
      "a: 1\nb: [1, 2, {c: 3}]\nd: {e: [], f: {}}\n",
      "a: ~\nb: null\nc:\nd: '~'\ne: \"null\"\nf: NULL\ng: ''\n",
      "a: &x [1, 2]\nb: *x\nc: &y text\nd: *y\n",
      "a: |\n  two\n  lines\nb: >\n  folded\n  text\n",
      "a: 'it''s'\nb: \"tab\\there\"\nc: -0.5e3\nd: true\ne: 0x1F\n",
      "list:\n  - x: 1\n    y: 2\n  - x: 3\n",
      "first: 1\n---\nsecond: 2\n",
      "a: {b: {c: {d: [[[1]]]}}}\n",
  };
  // A mapping of more keys than are looked up, with collections for values (made apart,
  // then inserted: found by fuzzing, a pointer to the parent that a deeper level moved).
  std::string wide = "top:\n";
  for (int i = 0; i < 40; ++i) {
    wide += "  k" + std::to_string(i) + ": {a: [1, {b: " + std::to_string(i) + "}], c: [[], {}]}\n";
  }
  documents.push_back(wide);
  for (const std::string& text : documents) {
    std::string error;
    const YAML::Node ours = Parse(text, &error);
    EXPECT_EQ(error, "") << text;
    EXPECT_TRUE(SameTree(ours, YAML::Load(text))) << text;
  }
}

TEST(YamlDocument, ARepeatedKeyIsReportedWithBothLinesAndTheFirstValueKept) {
  std::vector<std::string> repeated;
  const YAML::Node n = Parse("a:\n  b: 1\n  b: 2\nl:\n  - {k: 1, k: 2}\n", nullptr, &repeated);
  ASSERT_EQ(repeated.size(), 2u);
  EXPECT_EQ(repeated[0], "a.b: repeated at line 3 (first at line 2)");
  EXPECT_EQ(repeated[1], "l[0].k: repeated at line 5 (first at line 5)");
  EXPECT_EQ(n["a"]["b"].Scalar(), "1");
}

TEST(YamlDocument, BadDocumentsAreOneLineErrorsWithTheirLine) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"a: [1, 2\nb: 3\n", "YAML syntax error at line 2"},
      {"a: *nowhere\n", "line 1: alias *nowhere names no complete anchor before it"},
      {"a: &s [1, *s]\n", "line 1: alias *s names no complete anchor before it"},
      {"? [1, 2]\n: 3\n", "line 1: a mapping's key must be a scalar"},
      {std::string(100, '[') + std::string(100, ']'), "line 1: nested deeper than 64 levels"},
  };
  for (const auto& [text, expected] : cases) {
    std::string error;
    const YAML::Node n = Parse(text, &error);
    EXPECT_EQ(error.rfind(expected, 0), 0u) << text << " -> " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    EXPECT_TRUE(n.IsNull());
  }
}

TEST(YamlDocument, AManyKeyedMappingAndALongListLoadInLinearTime) {
  // Not timed: 200,000 entries would take minutes were an insertion to look the keys up.
  std::string text = "m:\n";
  for (int i = 0; i < 100000; ++i)
    text += "  k" + std::to_string(i) + ": " + std::to_string(i) + "\n";
  text += "l:\n";
  for (int i = 0; i < 100000; ++i) text += "  - {x: " + std::to_string(i) + "}\n";
  const YAML::Node n = Parse(text);
  EXPECT_EQ(n["m"].size(), 100000u);
  EXPECT_EQ(n["l"].size(), 100000u);
  EXPECT_EQ(n["l"][99999]["x"].Scalar(), "99999");
}

}  // namespace
}  // namespace mdock::config
