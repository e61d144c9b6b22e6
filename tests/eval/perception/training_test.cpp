#include "hybridcat/eval/perception/training.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <set>

#include "hybridcat/eval/perception/cross_validation.h"
#include "hybridcat/render/dataset.h"

namespace hybridcat::eval::perception {
namespace {

render::SceneOptions smallScenes() {
  render::SceneOptions options;
  options.width = 320;
  options.height = 240;
  return options;
}

// A quick training recipe: few small renders, few epochs.
PerceptionTrainingOptions quickTraining() {
  PerceptionTrainingOptions options;
  options.scenes = 48;
  options.scene = smallScenes();
  options.color.max_iterations = 400;
  options.shape.max_iterations = 400;
  options.threads = 2;
  return options;
}

// Writes held-out renders of red objects as photographs labeled `color`.
std::vector<io::LabelRow> redRendersLabeled(const std::string& color, std::size_t count) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("hybridcat_training_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::vector<io::LabelRow> rows;
  for (std::size_t index = 0; rows.size() < count; ++index) {
    const render::SceneSpec spec = render::datasetScene(render::kHeldOutSeed, index, smallScenes());
    if (spec.color != render::ColorClass::Red) continue;
    const auto file = dir / ("red_" + std::to_string(index) + ".png");
    cv::imwrite(file.string(), render::renderScene(spec).image);
    rows.push_back({file.string(), color, std::string(render::shapeClassOf(spec.kind)), "",
                    "object " + std::to_string(index), ""});
  }
  return rows;
}

// Share of the photographs the trained color network calls `color`.
double shareCalled(const PerceptionTrainingResult& models,
                   const std::vector<io::LabelRow>& photos,
                   const std::string& color) {
  auto perception = vision::Perception::paper(models.color, models.shape);
  EXPECT_TRUE(perception.ok());
  const PerceptionEvaluation result =
      evaluatePerception(*perception, photos.size(), labeledFiles(photos), 1);
  const auto& classes = result.color.classes();
  const auto c =
      static_cast<std::size_t>(std::find(classes.begin(), classes.end(), color) - classes.begin());
  return static_cast<double>(result.color.answered(c)) / static_cast<double>(photos.size());
}

TEST(TrainPerceptionModels, PhotographsTeachTheirLabels) {
  // Red objects labeled green: trained on renders alone the network calls them red; with the
  // photographs weighted heavily it calls them what the photographs say.
  const std::vector<io::LabelRow> photos = redRendersLabeled("green", 6);
  PerceptionTrainingOptions options = quickTraining();
  auto renders_only = trainPerceptionModels(options);
  ASSERT_TRUE(renders_only.ok()) << renders_only.error().message;
  options.photos = photos;
  options.photo_weight = 200;
  auto with_photos = trainPerceptionModels(options);
  ASSERT_TRUE(with_photos.ok()) << with_photos.error().message;
  EXPECT_EQ(with_photos->color_photos, 6u);
  EXPECT_EQ(with_photos->shape_photos, 6u);
  EXPECT_GT(with_photos->samples, renders_only->samples);
  EXPECT_LT(shareCalled(*renders_only, photos, "green"), 0.5);
  EXPECT_GE(shareCalled(*with_photos, photos, "green"), 0.8);
  EXPECT_NE(with_photos->color.provenance().find("plus 6 photographs"), std::string::npos);
}

TEST(TrainPerceptionModels, APhotographOfAnotherColorTrainsOnlyTheShapeNetwork) {
  PerceptionTrainingOptions options = quickTraining();
  options.photos = redRendersLabeled("other", 2);
  auto trained = trainPerceptionModels(options);
  ASSERT_TRUE(trained.ok()) << trained.error().message;
  EXPECT_EQ(trained->color_photos, 0u);
  EXPECT_EQ(trained->shape_photos, 2u);
}

TEST(TrainPerceptionModels, AnUnreadablePhotographIsAnErrorNamingIt) {
  PerceptionTrainingOptions options = quickTraining();
  options.photos = {{"/nonexistent/apple.jpg", "red", "circular", "", "", ""}};
  auto trained = trainPerceptionModels(options);
  ASSERT_FALSE(trained.ok());
  EXPECT_NE(trained.error().message.find("/nonexistent/apple.jpg"), std::string::npos);
  options.photos.clear();
  options.photo_weight = 0;
  EXPECT_FALSE(trainPerceptionModels(options).ok());
}

TEST(TrainPerceptionModels, ALightnessModelGetsTheLightnessExtractor) {
  PerceptionTrainingOptions options = quickTraining();
  options.color_inputs = vision::ColorInputs::ABL;
  auto trained = trainPerceptionModels(options);
  ASSERT_TRUE(trained.ok()) << trained.error().message;
  EXPECT_EQ(trained->color.inputCount(), 12);
  EXPECT_NE(trained->color.provenance().find("color inputs abl"), std::string::npos);
  auto perception = vision::Perception::paper(trained->color, trained->shape);
  ASSERT_TRUE(perception.ok()) << perception.error().message;
  const render::RenderedScene scene =
      render::renderScene(render::datasetScene(render::kHeldOutSeed, 0, smallScenes()));
  auto percept = perception->perceive(scene.image, "render 0");
  ASSERT_TRUE(percept.ok()) << percept.error().message;
  EXPECT_EQ(percept->inputs.at(0).size(), 12u);
}

TEST(TrainPerceptionModels, TheProvenanceNamesTheShadowTextureOnlyWhenUsed) {
  PerceptionTrainingOptions options = quickTraining();
  auto plain = trainPerceptionModels(options);
  ASSERT_TRUE(plain.ok()) << plain.error().message;
  EXPECT_EQ(plain->color.provenance().find("shadow texture"), std::string::npos);
  options.segmentation.shadow_texture = 3;
  auto textured = trainPerceptionModels(options);
  ASSERT_TRUE(textured.ok()) << textured.error().message;
  EXPECT_NE(textured->color.provenance().find("shadow texture 3"), std::string::npos);
  EXPECT_NE(textured->shape.provenance().find("shadow texture 3"), std::string::npos);
}

io::LabelRow row(const std::string& color, const std::string& group) {
  return {"f.png", color, "circular", "", group, ""};
}

TEST(AssignFolds, KeepsAGroupTogetherAndSharesEachColorOut) {
  // Two pictures each of four red and two green objects, and one row without a group.
  std::vector<io::LabelRow> rows;
  for (const char* object : {"r1", "r2", "r3", "r4"}) {
    rows.push_back(row("red", object));
    rows.push_back(row("red", object));
  }
  for (const char* object : {"g1", "g2"}) {
    rows.push_back(row("green", object));
    rows.push_back(row("green", object));
  }
  rows.push_back(row("green", ""));
  auto folds = assignFolds(rows, 2);
  ASSERT_TRUE(folds.ok());
  for (std::size_t i = 0; i + 1 < 12; i += 2) EXPECT_EQ((*folds)[i], (*folds)[i + 1]);
  std::set<std::size_t> red_folds;
  std::set<std::size_t> green_folds;
  for (std::size_t i = 0; i < 8; i += 2) red_folds.insert((*folds)[i]);
  for (std::size_t i = 8; i < 11; i += 2) green_folds.insert((*folds)[i]);
  EXPECT_EQ(red_folds.size(), 2u);
  EXPECT_EQ(green_folds.size(), 2u);
  std::size_t in_first = 0;
  for (std::size_t fold : *folds) in_first += fold == 0;
  EXPECT_GE(in_first, 5u);
  EXPECT_LE(in_first, 7u);
}

TEST(AssignFolds, RefusesMoreFoldsThanObjects) {
  const std::vector<io::LabelRow> rows{row("red", "a"), row("red", "a"), row("green", "b")};
  auto folds = assignFolds(rows, 3);
  ASSERT_FALSE(folds.ok());
  EXPECT_NE(folds.error().message.find("2 objects"), std::string::npos);
  EXPECT_FALSE(assignFolds(rows, 1).ok());
}

TEST(CrossValidatePerception, PerceivesEveryPhotographOnceInEachArm) {
  CrossValidationOptions options;
  options.folds = 2;
  options.training = quickTraining();
  const std::vector<io::LabelRow> photos = redRendersLabeled("red", 4);
  auto result = crossValidatePerception(photos, options);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_EQ(result->folds, 2u);
  EXPECT_EQ(result->groups, 4u);
  EXPECT_EQ(result->with_photos.images, 4u);
  EXPECT_EQ(result->renders_only.images, 4u);
  EXPECT_EQ(result->with_photos.color.total(), 4u);
  EXPECT_EQ(result->renders_only.shape.total(), 4u);
  // Each fold's answers go back to their rows.
  ASSERT_EQ(result->with_photos.answers.size(), photos.size());
  for (std::size_t i = 0; i < photos.size(); ++i) {
    EXPECT_EQ(result->with_photos.answers[i].name, photos[i].file) << i;
    EXPECT_EQ(result->renders_only.answers[i].name, photos[i].file) << i;
  }
}

}  // namespace
}  // namespace hybridcat::eval::perception
