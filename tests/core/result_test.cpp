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

}  // namespace
}  // namespace airground
