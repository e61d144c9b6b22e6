#include "hybridcat/core/schema.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "hybridcat/core/action_set.h"

namespace hybridcat {
namespace {

TEST(Schema, SortingScenarioLayout) {
  const Schema schema = Schema::sortingScenario();
  EXPECT_EQ(schema.featureCount(), 2u);
  EXPECT_EQ(schema.valueCount(), 6u);
  EXPECT_EQ(schema.offset(1), 4u);
  EXPECT_EQ(schema.width(1), 2u);
  EXPECT_EQ(schema.findFeature("shape"), 1u);
  EXPECT_EQ(schema.describe(), "color(red,green,yellow,brown) shape(circular,rectangular)");
}

TEST(Schema, RejectsBadDeclarations) {
  EXPECT_FALSE(Schema::create({}).ok());
  EXPECT_FALSE(Schema::create({{"color", {}}}).ok());
  EXPECT_FALSE(Schema::create({{"co_lor", {"red"}}}).ok());
  EXPECT_FALSE(Schema::create({{"color", {"red", "red"}}}).ok());
  EXPECT_FALSE(Schema::create({{"a", {"x"}}, {"a", {"y"}}}).ok());
  EXPECT_FALSE(Schema::create({{"a", {"x y"}}}).ok());
  EXPECT_TRUE(Schema::create({{"a", {"dark_red"}}}).ok());
}

TEST(Schema, ValidateObjectNamesTheFault) {
  const Schema schema = Schema::sortingScenario();
  const std::vector<double> short_object{1, 0, 0};
  auto status = schema.validateObject(short_object);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("3 values"), std::string::npos);
  EXPECT_NE(status.error().message.find("needs 6"), std::string::npos);

  const std::vector<double> nan_object{1, 0, 0, 0, std::numeric_limits<double>::quiet_NaN(), 0};
  status = schema.validateObject(nan_object);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("shape_circular is NaN"), std::string::npos);

  const std::vector<double> out_of_range{1, 0, 1.5, 0, 1, 0};
  status = schema.validateObject(out_of_range);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("color_yellow"), std::string::npos);
  EXPECT_NE(status.error().message.find("outside [0, 1]"), std::string::npos);

  const std::vector<double> infinite{1, 0, 0, 0, std::numeric_limits<double>::infinity(), 0};
  EXPECT_FALSE(schema.validateObject(infinite).ok());
}

TEST(ActionSet, LookupNamesTheUnknownAction) {
  const ActionSet actions = ActionSet::sortingScenario();
  EXPECT_EQ(actions.lookup("fruit-basket").value(), 1u);
  auto missing = actions.lookup("oven");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("'oven'"), std::string::npos);
  EXPECT_NE(missing.error().message.find("toy-box"), std::string::npos);
  EXPECT_FALSE(ActionSet::create({"a", "a"}).ok());
  EXPECT_FALSE(ActionSet::create({}).ok());
}

}  // namespace
}  // namespace hybridcat
