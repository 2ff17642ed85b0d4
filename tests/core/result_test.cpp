#include <gtest/gtest.h>

#include <string>

#include "airground/core/result.h"

namespace airground {
namespace {

Result<int> parsePositive(int x) {
  if (x <= 0) return makeError("argument --n: must be positive, got " + std::to_string(x));
  return x;
}

TEST(Result, HoldsTheValueOnSuccess) {
  Result<int> r = parsePositive(3);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(*r, 3);
}

TEST(Result, HoldsTheMessageOnFailure) {
  Result<int> r = parsePositive(-2);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "argument --n: must be positive, got -2");
}

TEST(Status, OkStatusIsOk) { EXPECT_TRUE(okStatus().ok()); }

TEST(OneLine, PutsAMultiLineLibraryMessageOnOneLine) {
  EXPECT_EQ(oneLine("OpenCV(4.6.0) alloc.cpp:73: error: (-4) Failed\r\nin function 'f'\n"),
            "OpenCV(4.6.0) alloc.cpp:73: error: (-4) Failed  in function 'f'");
  EXPECT_EQ(oneLine("plain"), "plain");
}

TEST(MakeError, KeepsAMessageQuotingALineBreakOnOneLine) {
  // A path from a user's file, as the world file's camera reference gave it (fuzz_world).
  const std::string path = std::string("/tmp/calib/\xff\r") + "a.xml";
  EXPECT_EQ(makeError(path + ": no such file").message, "/tmp/calib/\xff\\ra.xml: no such file");
  EXPECT_EQ(makeError(std::string("a\nb\tc\x01" "d\x7f")).message, "a\\nb\\tc\\x01d\\x7f");
  EXPECT_EQ(makeError("plain: 'x' is not a number").message, "plain: 'x' is not a number");
}

}  // namespace
}  // namespace airground
