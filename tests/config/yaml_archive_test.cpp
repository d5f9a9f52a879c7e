// The YAML side of the one description of a struct: reading collects every problem,
// repeated keys are errors with their lines, and what is written reads back the same.
#include "mdock/config/yaml_archive.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include "mdock/config/system_config.hpp"

namespace mdock::config {
namespace {

struct Inner {
  int count = 3;
  template <class A>
  void Serialize(A& a) {
    a.Field("count", count, util::In(0, 10));
  }
};

struct Sample {
  double ratio = 0.5;
  std::string name = "x";
  bool flag = false;
  std::array<int, 3> colour{1, 2, 3};
  double required = 0.0;
  Inner inner;
  std::vector<Inner> list;
  template <class A>
  void Serialize(A& a) {
    a.Field("ratio", ratio, util::In(0.0, 1.0));
    a.Field("name", name);
    a.Field("flag", flag);
    a.Field("colour", colour, util::In(0, 255));
    a.Field("required", required, util::Required());
    a.Section("inner", inner);
    a.List("list", list);
  }
};

std::vector<std::string> Read(const std::string& yaml, Sample& s) {
  std::vector<std::string> problems;
  const YAML::Node root = LoadYamlDocument(yaml, "t.yaml");
  YamlReader::ReadMapping(root, "", s, problems);
  return problems;
}

TEST(YamlArchive, ReadsEveryFieldAndNamesEveryProblemByItsPath) {
  Sample s;
  EXPECT_TRUE(
      Read("ratio: 0.25\nname: y\nflag: true\ncolour: [9, 8, 7]\nrequired: 1\ninner: {count: 5}\n"
           "list: [{count: 1}, {count: 2}]\n",
           s)
          .empty());
  EXPECT_EQ(s.ratio, 0.25);
  EXPECT_EQ(s.name, "y");
  EXPECT_TRUE(s.flag);
  EXPECT_EQ(s.colour, (std::array<int, 3>{9, 8, 7}));
  EXPECT_EQ(s.inner.count, 5);
  ASSERT_EQ(s.list.size(), 2u);
  EXPECT_EQ(s.list[1].count, 2);

  Sample t;
  const std::vector<std::string> p = Read(
      "ratio: high\nflag: maybe\ncolour: [1, 2]\ninner: {count: 2.5, cuont: 1}\nlist: [{count: x}, "
      "3]\nextra: 1\n",
      t);
  const std::vector<std::string> expected = {"ratio: expected a finite number, got 'high'",
                                             "flag: expected true or false, got 'maybe'",
                                             "colour: expected a list of 3 integers",
                                             "required: missing",
                                             "inner.count: expected an integer, got '2.5'",
                                             "inner.cuont: unknown key",
                                             "list[0].count: expected an integer, got 'x'",
                                             "list[1]: expected a mapping",
                                             "extra: unknown key"};
  EXPECT_EQ(p, expected);
  EXPECT_EQ(t.ratio, 0.5);  // a bad value keeps the default
}

TEST(YamlArchive, ARepeatedKeyIsAnErrorNamingTheKeyAndBothLines) {
  try {
    LoadYamlDocument(
        "camera:\n  tilt_deg: 15\n  width_px: 640\n  tilt_deg: 20\ndocking: {}\ndocking: {}\n",
        "w.yaml");
    FAIL() << "a repeated key was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "w.yaml: camera.tilt_deg: repeated at line 4 (first at line 2); docking: repeated at "
              "line 6 (first at line "
              "5)");
  }
  // In a list's mappings too.
  EXPECT_THROW(LoadYamlDocument("l:\n  - {a: 1, a: 2}\n", "w.yaml"), ConfigError);
  EXPECT_NO_THROW(LoadYamlDocument("a: {b: 1}\nc: {b: 1}\n", "w.yaml"));
}

// Found by fuzzing (tests/fuzz/corpus/config): a quoted key or value holding a newline
// was echoed into the error, which then took two lines.
TEST(YamlArchive, AnErrorIsOneLineWhateverTheFileHolds) {
  try {
    ParseSystemConfig("camera:\n  \"tilt\\ndeg\": 15\n  width_px: \"6\\r4\\x01\"\n", "w.yaml");
    FAIL() << "an unknown key was accepted";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find_first_of("\n\r\x01"), std::string::npos) << what;
    EXPECT_NE(what.find("camera.tilt\\ndeg: unknown key"), std::string::npos) << what;
    EXPECT_NE(what.find("6\\r4\\x01"), std::string::npos) << what;
  }
}

TEST(YamlArchive, WhatIsWrittenReadsBackToTheSameValues) {
  Sample s;
  s.ratio = 1.0 / 3.0;
  s.name = "true";  // text that looks like a bool stays text
  s.flag = true;
  s.required = 6.02214076e23;
  s.inner.count = -7;
  s.list = {Inner{4}, Inner{0}};
  const std::string text = WriteYaml(s);
  Sample back;
  back.list = {Inner{9}};
  ASSERT_TRUE(Read(text, back).empty()) << text;
  EXPECT_EQ(back.ratio, s.ratio);
  EXPECT_EQ(back.name, "true");
  EXPECT_TRUE(back.flag);
  EXPECT_EQ(back.required, s.required);
  EXPECT_EQ(back.inner.count, -7);
  ASSERT_EQ(back.list.size(), 2u);
  EXPECT_EQ(back.list[0].count, 4);
  EXPECT_EQ(WriteYaml(back), text);
  for (double v : {0.1, 1e-300, 123456789.0, -2.5e-7, std::nextafter(1.0, 2.0)}) {
    EXPECT_EQ(std::stod(YamlWriter::FormatDouble(v)), v) << YamlWriter::FormatDouble(v);
  }
  EXPECT_EQ(YamlWriter::FormatDouble(0.4463062834512, 10), "0.4463062835");
}

TEST(YamlArchive, OnlyASmallRegularFileIsRead) {
  auto what = [](const std::string& path) {
    try {
      ReadTextFile(path);
      return std::string("read");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
  };
  EXPECT_EQ(what("/dev/zero"), "/dev/zero: is not a regular file");  // would never end
  EXPECT_EQ(what("/nonexistent.yaml"), "/nonexistent.yaml: cannot open the file");
  EXPECT_EQ(what("/tmp"), "/tmp: is a directory, not a file");
  const std::string big = "/tmp/mdock_big_" + std::to_string(::getpid()) + ".yaml";
  {
    std::ofstream out(big);
    out << std::string((16u << 20) + 1, '#');
  }
  EXPECT_EQ(what(big), big + ": is 16777217 bytes; a configuration file is at most 16777216 bytes");
  std::remove(big.c_str());
}

TEST(YamlArchive, TheValidatorChecksTheSameRangesTheFileIsReadWith) {
  Sample s;
  s.ratio = 2.0;
  s.colour = {0, 256, 0};
  s.list = {Inner{11}};
  const std::vector<std::string> p = util::ValidateFields(s, "top");
  const std::vector<std::string> expected = {"top.ratio: must be in [0, 1], got 2",
                                             "top.colour[1]: must be in [0, 255], got 256",
                                             "top.list[0].count: must be in [0, 10], got 11"};
  EXPECT_EQ(p, expected);
}

}  // namespace
}  // namespace mdock::config
