#include "hybridcat/eval/perception/evaluation.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "hybridcat/eval/perception/confusion_matrix.h"
#include "hybridcat/render/dataset.h"

namespace hybridcat::eval::perception {
namespace {

TEST(ConfusionMatrix, RecallAndPrecisionFollowThePapersDefinitions) {
  ConfusionMatrix m({"red", "brown"});
  // 4 red objects: 3 called red, 1 called brown; 2 brown objects: both brown; 1 red unanswered.
  for (int i = 0; i < 3; ++i) m.add("red", 0);
  m.add("red", 1);
  m.add("brown", 1);
  m.add("brown", 1);
  m.add("red", std::nullopt);
  EXPECT_EQ(m.support(0), 5u);
  EXPECT_DOUBLE_EQ(m.recall(0), 3.0 / 5.0);  // P(Y=red | X=red), the failure counts
  EXPECT_DOUBLE_EQ(m.precision(0), 1.0);     // P(X=red | Y=red)
  EXPECT_DOUBLE_EQ(m.recall(1), 1.0);
  EXPECT_DOUBLE_EQ(m.precision(1), 2.0 / 3.0);  // one of three "brown" answers was red
  EXPECT_DOUBLE_EQ(m.accuracy(), 5.0 / 7.0);
  EXPECT_EQ(m.counts()[0][2], 1u);  // the "none" column
}

TEST(ConfusionMatrix, UnknownTruthsGetTheirOwnRow) {
  ConfusionMatrix m({"red", "green"});
  m.add("other", 1);
  m.add("other", 1);
  m.add("red", 0);
  ASSERT_EQ(m.unknown().count("other"), 1u);
  EXPECT_EQ(m.unknown().at("other")[1], 2u);
  EXPECT_EQ(m.total(), 1u);                 // unknown objects are not in the known-class totals
  EXPECT_TRUE(std::isnan(m.precision(1)));  // nothing of a known class was called green
}

TEST(ConfusionMatrix, MergeAddsTheCountsOfAnother) {
  ConfusionMatrix a({"red", "green"});
  a.add("red", 0);
  a.add("other", 1);
  ConfusionMatrix b({"red", "green"});
  b.add("red", 1);
  b.add("other", 1);
  b.add("purple", std::nullopt);
  a.merge(b);
  EXPECT_EQ(a.counts()[0][0], 1u);
  EXPECT_EQ(a.counts()[0][1], 1u);
  EXPECT_EQ(a.unknown().at("other")[1], 2u);
  EXPECT_EQ(a.unknown().at("purple")[2], 1u);
  EXPECT_THROW(a.merge(ConfusionMatrix({"red"})), std::invalid_argument);
}

// A file of its own per test: CTest runs the tests of this file in parallel processes.
std::filesystem::path writeLabels(const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "hybridcat_labels_test";
  std::filesystem::create_directories(dir);
  const auto path =
      dir / (std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
             std::to_string(::getpid()) + ".csv");
  std::ofstream(path) << text;
  return path;
}

TEST(ReadLabelsCsv, TakesColumnsByNameAndPathsRelativeToTheFile) {
  const auto path = writeLabels(
      "id,shape,file,color,notes\n1,circular,a.png,red,shiny\n"
      "2,rectangular,/abs/b.jpg,other,\"quoted, with comma\"\n");
  auto rows = io::readLabelsCsv(path.string());
  ASSERT_TRUE(rows.ok()) << rows.error().message;
  ASSERT_EQ(rows->size(), 2u);
  EXPECT_EQ((*rows)[0].file, (path.parent_path() / "a.png").string());
  EXPECT_EQ((*rows)[0].color, "red");
  EXPECT_EQ((*rows)[0].shape, "circular");
  EXPECT_EQ((*rows)[1].file, "/abs/b.jpg");
  EXPECT_EQ((*rows)[1].color, "other");
}

TEST(ReadLabelsCsv, NamesTheMissingColumnAndTheShortLine) {
  auto no_shape = io::readLabelsCsv(writeLabels("file,color\na.png,red\n").string());
  ASSERT_FALSE(no_shape.ok());
  EXPECT_NE(no_shape.error().message.find("file, color and shape"), std::string::npos);
  auto short_line = io::readLabelsCsv(writeLabels("file,color,shape\na.png,red\n").string());
  ASSERT_FALSE(short_line.ok());
  EXPECT_NE(short_line.error().message.find(":2:"), std::string::npos);
}

TEST(ReadLabelsCsv, ReadsWhatRenderWritesAndSkipsItsProvenanceLine) {
  std::vector<io::RenderedLabelRow> written(2);
  written[0].label = {"scene_0.png", "red", "circular", "scene_0_mask.png", "", ""};
  written[0].object = "apple";
  written[0].color_range = "typical";
  written[0].background = "wood";
  written[1].label = {"scene_1.png", "brown", "rectangular", "scene_1_mask.png", "", ""};
  written[1].object = "box";
  written[1].elongated = true;
  std::ostringstream out;
  const Provenance provenance = makeProvenance("hybridcat-render-labels", 1, "palette ranges", 7);
  ASSERT_TRUE(io::writeRenderedLabelsCsv(out, written, true, provenance, "labels.csv").ok());
  EXPECT_EQ(out.str().rfind(provenanceComment(provenance) + "\nfile,color,shape,object,", 0), 0u);
  const auto path = writeLabels(out.str() + "# a note of one's own\n");
  auto rows = io::readLabelsCsv(path.string());
  ASSERT_TRUE(rows.ok()) << rows.error().message;
  ASSERT_EQ(rows->size(), 2u);
  EXPECT_EQ((*rows)[1].file, (path.parent_path() / "scene_1.png").string());
  EXPECT_EQ((*rows)[1].color, "brown");
  EXPECT_EQ((*rows)[1].shape, "rectangular");
  EXPECT_EQ((*rows)[0].mask, (path.parent_path() / "scene_0_mask.png").string());
  // The header's line is still named in errors after a comment line.
  auto no_shape =
      io::readLabelsCsv(writeLabels("# made by hand\nfile,color\na.png,red\n").string());
  ASSERT_FALSE(no_shape.ok());
  EXPECT_NE(no_shape.error().message.find(":2:"), std::string::npos) << no_shape.error().message;
}

TEST(ObjectOfRows, RowsOfAGroupAreOneObjectAndARowWithoutOneIsItsOwn) {
  const std::vector<io::LabelRow> rows{{"a1.png", "red", "circular", "", "apple", ""},
                                       {"x.png", "red", "circular", "", "", ""},
                                       {"b.png", "green", "circular", "", "bear", ""},
                                       {"a2.png", "red", "circular", "", "apple", ""},
                                       {"y.png", "red", "circular", "", "", ""}};
  EXPECT_EQ(io::objectOfRows(rows), (std::vector<std::size_t>{0, 1, 2, 0, 3}));
}

TEST(EvaluatePerception, CountsUnreadableImagesAsUnanswered) {
  auto perception = vision::Perception::withShippedModels();
  ASSERT_TRUE(perception.ok());
  std::vector<io::LabelRow> rows{{"/nonexistent.png", "red", "circular", "", "", ""}};
  const PerceptionEvaluation result = evaluatePerception(*perception, 1, labeledFiles(rows), 1);
  ASSERT_EQ(result.failures.size(), 1u);
  EXPECT_EQ(result.color.counts()[0][4], 1u);
  EXPECT_DOUBLE_EQ(result.color.recall(0), 0.0);
}

TEST(EvaluatePerception, HeldOutRendersAreMostlyRight) {
  auto perception = vision::Perception::withShippedModels();
  ASSERT_TRUE(perception.ok());
  render::SceneOptions options;
  options.width = 320;
  options.height = 240;
  const PerceptionEvaluation result =
      evaluatePerception(*perception, 32, renderedImages(render::kHeldOutSeed, options), 2);
  EXPECT_EQ(result.images, 32u);
  EXPECT_EQ(result.color.total(), 32u);
  EXPECT_GE(result.color.accuracy(), 0.9);
  EXPECT_GE(result.shape.accuracy(), 0.9);
  ASSERT_EQ(result.mask_iou.size(), 32u - result.failures.size());

  // Every image's answers, consistent with the tallies.
  ASSERT_EQ(result.answers.size(), 32u);
  std::size_t color_misread = 0;
  std::size_t unanswered = 0;
  for (const ImageAnswer& answer : result.answers) {
    EXPECT_FALSE(answer.name.empty());
    EXPECT_EQ(answer.mask_iou.has_value(), !answer.color_answer.empty());
    if (answer.color_answer.empty()) ++unanswered;
    if (answer.colorMisread(result.color)) ++color_misread;
  }
  EXPECT_EQ(unanswered, result.failures.size());
  std::size_t right = 0;
  for (std::size_t c = 0; c < result.color.classes().size(); ++c) {
    right += result.color.counts()[c][c];
  }
  EXPECT_EQ(color_misread, 32u - right);
}

TEST(ImageAnswer, AnUnknownLabelIsNeverMisread) {
  const ConfusionMatrix known({"red", "green"});
  ImageAnswer answer{"a.png",      "other",      "circular", "red", "circular",
                     std::nullopt, std::nullopt, "",         {}};
  EXPECT_FALSE(answer.colorMisread(known));
  answer.color = "green";
  EXPECT_TRUE(answer.colorMisread(known));
  answer.color_answer.clear();  // no answer to a known label is a misreading too
  EXPECT_TRUE(answer.colorMisread(known));
}

}  // namespace
}  // namespace hybridcat::eval::perception
