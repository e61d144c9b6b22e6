#include "hybridcat/eval/perception/evaluation_json.h"

#include <gtest/gtest.h>

namespace hybridcat::eval::perception {
namespace {

TEST(EvaluationJson, ATableByClassWithItsConfusionAndUnknownColors) {
  ConfusionMatrix m({"red", "green"});
  m.add("red", 0);
  m.add("red", 1);
  m.add("green", 1);
  m.add("green", std::nullopt);  // no answer
  m.add("orange", 0);            // a color the networks do not know
  const auto json = confusionToJson(m);
  EXPECT_EQ(json["red"]["support"], 2);
  EXPECT_DOUBLE_EQ(json["red"]["recall"].get<double>(), 0.5);
  EXPECT_EQ(json["confusion"]["green"], (std::vector<std::size_t>{0, 1, 1}));
  EXPECT_EQ(json["confusion_columns"].back(), "none");
  EXPECT_TRUE(json["unknown"].contains("orange"));
}

TEST(EvaluationJson, ThePapersTableHasItsSixClassesOnly) {
  const auto red = paperTableEntry("red");
  ASSERT_TRUE(red.has_value());
  EXPECT_DOUBLE_EQ(red->recall, 0.82);
  EXPECT_DOUBLE_EQ(red->precision, 1.0);
  EXPECT_DOUBLE_EQ(paperTableEntry("rectangular")->recall, 0.97);
  EXPECT_FALSE(paperTableEntry("orange").has_value());
}

}  // namespace
}  // namespace hybridcat::eval::perception
