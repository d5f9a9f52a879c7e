#include "mdock/util/printable.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mdock::util {
namespace {

TEST(Printable, ControlCharactersAreEscapedAndTheRestKept) {
  EXPECT_EQ(Printable("plain text, UTF-8: \xc2\xb0"), "plain text, UTF-8: \xc2\xb0");
  EXPECT_EQ(Printable("a\nb\rc\td"), "a\\nb\\rc\\td");
  EXPECT_EQ(Printable(std::string("x\0y\x1b[2J\x7f", 8)), "x\\x00y\\x1b[2J\\x7f");
  EXPECT_EQ(Printable(""), "");
}

}  // namespace
}  // namespace mdock::util
