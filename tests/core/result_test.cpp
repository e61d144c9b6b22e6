#include "hybridcat/core/result.h"

#include <gtest/gtest.h>

#include <string>

namespace hybridcat {
namespace {

TEST(Result, HoldsValueOrError) {
  Result<int> good = 3;
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(*good, 3);

  Result<int> bad = Error{ErrorCode::InvalidInput, "no"};
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::InvalidInput);
  EXPECT_EQ(bad.error().message, "no");
}

TEST(Result, ReadingTheValueOfAnErrorThrows) {
  Result<std::string> bad = Error{ErrorCode::IoError, "disk gone"};
  EXPECT_THROW((void)bad.value(), BadResultAccess);
}

TEST(ErrorCode, HasStableNames) {
  EXPECT_EQ(toString(ErrorCode::InvalidArgument), "invalid-argument");
  EXPECT_EQ(toString(ErrorCode::ParseError), "parse-error");
}

}  // namespace
}  // namespace hybridcat
