#include "hybridcat/core/enum_names.h"

#include <gtest/gtest.h>

namespace hybridcat::testing_enum {

enum class Fruit { Apple, Pear };
constexpr EnumNames<Fruit, 2> kFruitNames{"fruit",
                                          {{{Fruit::Apple, "apple"}, {Fruit::Pear, "pear"}}}};
const EnumNames<Fruit, 2>& enumNames(Fruit) { return kFruitNames; }

TEST(EnumNames, BothDirectionsFromOneTable) {
  EXPECT_EQ(kFruitNames.name(Fruit::Pear), "pear");
  EXPECT_EQ(fromString<Fruit>("apple").value(), Fruit::Apple);
  EXPECT_EQ(kFruitNames.names(), (std::vector<std::string>{"apple", "pear"}));
  const auto unknown = fromString<Fruit>("plum");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().code, ErrorCode::InvalidArgument);
  EXPECT_EQ(unknown.error().message, "unknown fruit 'plum' (known: apple, pear)");
}

}  // namespace hybridcat::testing_enum
