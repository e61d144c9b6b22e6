#include "hybridcat/eval/perception/evaluation_json.h"

#include <gtest/gtest.h>

#include "hybridcat/vision/perception.h"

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

TEST(EvaluationJson, TheMaskOverlapSummaryReadsTheQuantilesAndTheShareAboveNineTenths) {
  EXPECT_FALSE(summariseMaskOverlap({}).has_value());
  const auto overlap = summariseMaskOverlap({0.95, 0.5, 0.92, 0.99}).value();
  EXPECT_DOUBLE_EQ(overlap.share_at_least_0_9, 0.75);
  EXPECT_GT(overlap.median, 0.9);
  EXPECT_LT(overlap.p10, 0.9);
}

TEST(EvaluationJson, TheEvaluationDocumentHasBothTablesTheModelsAndEveryAnswer) {
  auto perception = vision::Perception::withShippedModels();
  ASSERT_TRUE(perception.ok());
  std::vector<io::LabelRow> rows{{"/nonexistent.png", "red", "circular", "", "", ""}};
  const PerceptionEvaluation evaluation = evaluatePerception(*perception, 1, labeledFiles(rows), 1);
  const EvaluatedImages images{"accurate", "labels.csv", std::nullopt, "", 0};
  const auto document = evaluationDocument(evaluation, *perception, images);
  EXPECT_EQ(document.at("source"), "labels.csv");
  EXPECT_EQ(document.at("images"), 1);
  EXPECT_EQ(document.at("failed"), 1);
  EXPECT_EQ(document.at("failures").size(), 1u);
  EXPECT_EQ(document.at("color"), confusionToJson(evaluation.color));
  EXPECT_TRUE(document.at("models").contains("color"));
  EXPECT_TRUE(document.at("models").contains("shape"));
  EXPECT_EQ(document.at("answers"), answersToJson(evaluation));
  EXPECT_FALSE(document.contains("seed"));
  EXPECT_FALSE(document.contains("mask_iou"));  // a photograph has no true mask
  EXPECT_FALSE(document.contains("neighbours"));

  const EvaluatedImages compared{"accurate", "labels.csv", std::nullopt, "", 3};
  const auto with_neighbours = evaluationDocument(evaluation, *perception, compared, &evaluation);
  EXPECT_EQ(with_neighbours.at("neighbours").at("k"), 3);
}

}  // namespace
}  // namespace hybridcat::eval::perception
