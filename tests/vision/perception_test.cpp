#include "hybridcat/vision/perception.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "hybridcat/render/dataset.h"

namespace hybridcat::vision {
namespace {

std::size_t argmax(const std::vector<double>& values) {
  return static_cast<std::size_t>(std::max_element(values.begin(), values.end()) - values.begin());
}

cv::Mat renderOf(render::ObjectKind kind, render::ColorClass color, std::uint64_t seed) {
  render::SceneOptions options;
  options.hard_case_rate = 0;
  Rng rng(seed);
  return render::renderScene(render::randomScene(kind, color, options, rng)).image;
}

TEST(Perception, ShippedModelsGiveTheSortingScenarioSchema) {
  auto perception = Perception::withShippedModels();
  ASSERT_TRUE(perception.ok()) << perception.error().message;
  EXPECT_EQ(perception->schema(), Schema::sortingScenario());
  EXPECT_EQ(perception->channels()[0].classifier.hiddenNodes(), 10);
  EXPECT_EQ(perception->channels()[1].classifier.hiddenNodes(), 2);
  // They say how they were made: `hybridcat train` with its defaults.
  for (const FeatureChannel& channel : perception->channels()) {
    EXPECT_EQ(channel.classifier.provenance().rfind("hybridcat train: palette ranges, seed 2011, "
                                                    "3200 scenes of 640x480",
                                                    0),
              0u)
        << channel.classifier.provenance();
  }
}

TEST(Perception, RecognisesTypicalRenders) {
  auto perception = Perception::withShippedModels();
  ASSERT_TRUE(perception.ok());
  struct Case {
    render::ObjectKind kind;
    render::ColorClass color;
    std::size_t shape;
  };
  const Case cases[] = {{render::ObjectKind::Apple, render::ColorClass::Red, 0},
                        {render::ObjectKind::Ball, render::ColorClass::Green, 0},
                        {render::ObjectKind::Box, render::ColorClass::Yellow, 1},
                        {render::ObjectKind::Block, render::ColorClass::Brown, 1}};
  for (const Case& c : cases) {
    auto percept = perception->perceive(renderOf(c.kind, c.color, 11));
    ASSERT_TRUE(percept.ok()) << percept.error().message;
    EXPECT_EQ(argmax(percept->percentages[0]), static_cast<std::size_t>(c.color));
    EXPECT_EQ(argmax(percept->percentages[1]), c.shape);
    const std::vector<double> values = percept->featureValues();
    ASSERT_EQ(values.size(), 6u);
    EXPECT_TRUE(perception->schema().validateObject(values).ok());
  }
}

TEST(Perception, ColorsOfNoneOfTheClassesAreUnknownAndTheClassesAreNot) {
  auto perception = Perception::withShippedModels();
  ASSERT_TRUE(perception.ok());
  ASSERT_NE(perception->channels()[0].classifier.novelty(), nullptr);
  EXPECT_EQ(perception->channels()[1].classifier.novelty(), nullptr);
  render::SceneOptions options;
  options.hard_case_rate = 0;
  std::size_t far = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    Rng rng(seed);
    const render::SceneSpec spec =
        render::randomScene(render::ObjectKind::Ball, render::ColorClass::Other, options, rng);
    auto percept = perception->perceive(render::renderScene(spec).image);
    ASSERT_TRUE(percept.ok()) << percept.error().message;
    ASSERT_EQ(percept->novelty.size(), 2u);
    ASSERT_TRUE(percept->novelty[0].has_value());
    EXPECT_FALSE(percept->novelty[1].has_value());  // the shape model has no novelty model
    EXPECT_FALSE(percept->unknown[1]);
    // Blue and purple lie far from every class in a and b (docs/perception.md, P12).
    if (spec.color_range == "blue" || spec.color_range == "purple") {
      ++far;
      EXPECT_TRUE(percept->unknown[0]) << spec.color_range << " seed " << seed;
      EXPECT_GT(*percept->novelty[0], 1.0);
    }
  }
  EXPECT_GE(far, 4u);
  for (render::ColorClass color : {render::ColorClass::Red, render::ColorClass::Green,
                                   render::ColorClass::Yellow, render::ColorClass::Brown}) {
    auto percept = perception->perceive(renderOf(render::ObjectKind::Apple, color, 11));
    ASSERT_TRUE(percept.ok());
    EXPECT_FALSE(percept->unknown[0]) << render::toString(color);
    EXPECT_LT(*percept->novelty[0], 1.0) << render::toString(color);
  }
}

TEST(Perception, TheUnknownLimitDecidesAndMustBePositive) {
  PerceptionOptions never;
  never.unknown_above = std::numeric_limits<double>::infinity();
  auto lenient = Perception::withShippedModels(never);
  PerceptionOptions strict;
  strict.unknown_above = 1e-9;
  auto everything = Perception::withShippedModels(strict);
  ASSERT_TRUE(lenient.ok() && everything.ok());
  const cv::Mat image = renderOf(render::ObjectKind::Box, render::ColorClass::Yellow, 3);
  auto a = lenient->perceive(image);
  auto b = everything->perceive(image);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_FALSE(a->unknown[0]);
  EXPECT_TRUE(b->unknown[0]);
  EXPECT_EQ(a->novelty, b->novelty);
  EXPECT_EQ(a->percentages, b->percentages);  // the limit changes the verdict only
  PerceptionOptions zero;
  zero.unknown_above = 0.0;
  auto refused = Perception::withShippedModels(zero);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("unknown"), std::string::npos);
}

TEST(Perception, AnUnknownColorCanBeAValueOfItsOwnForTheLearner) {
  PerceptionOptions options;
  options.unknown_as_value = true;
  auto perception = Perception::withShippedModels(options);
  ASSERT_TRUE(perception.ok()) << perception.error().message;
  const std::vector<std::string> colors{"red", "green", "yellow", "brown", kUnknownValue};
  EXPECT_EQ(perception->schema().feature(0).characteristics, colors);
  EXPECT_EQ(perception->schema().feature(1), Schema::sortingScenario().feature(1));
  render::SceneOptions scene;
  scene.hard_case_rate = 0;
  bool saw_unknown = false;
  for (std::uint64_t seed = 1; seed <= 6 && !saw_unknown; ++seed) {
    Rng rng(seed);
    const auto spec =
        render::randomScene(render::ObjectKind::Block, render::ColorClass::Other, scene, rng);
    auto percept = perception->perceive(render::renderScene(spec).image);
    ASSERT_TRUE(percept.ok());
    if (!percept->unknown[0]) continue;
    saw_unknown = true;
    const std::vector<double> values = percept->featureValues();
    ASSERT_EQ(values.size(), 7u);
    EXPECT_EQ(std::vector<double>(values.begin(), values.begin() + 5),
              (std::vector<double>{0, 0, 0, 0, 1}));
    EXPECT_TRUE(perception->schema().validateObject(values).ok());
    // The network's own percentages are still there for a person to read.
    EXPECT_EQ(percept->percentages[0].size(), 4u);
  }
  EXPECT_TRUE(saw_unknown);
  auto red = perception->perceive(renderOf(render::ObjectKind::Apple, render::ColorClass::Red, 11));
  ASSERT_TRUE(red.ok());
  const std::vector<double> values = red->featureValues(0);
  ASSERT_EQ(values.size(), 5u);
  EXPECT_EQ(values[4], 0.0);
  EXPECT_EQ(std::vector<double>(values.begin(), values.begin() + 4), red->percentages[0]);
}

TEST(Perception, ParallelChannelsGiveTheSameAnswer) {
  PerceptionOptions parallel;
  parallel.parallel = true;
  auto one = Perception::withShippedModels();
  auto two = Perception::withShippedModels(parallel);
  ASSERT_TRUE(one.ok() && two.ok());
  const cv::Mat image = renderOf(render::ObjectKind::Apple, render::ColorClass::Brown, 5);
  auto a = one->perceive(image);
  auto b = two->perceive(image);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->inputs, b->inputs);
  EXPECT_EQ(a->percentages, b->percentages);
  EXPECT_EQ(a->novelty, b->novelty);
}

TEST(Perception, SameImageSameAnswerOnAnyHistory) {
  auto perception = Perception::withShippedModels();
  ASSERT_TRUE(perception.ok());
  const cv::Mat image = renderOf(render::ObjectKind::Ball, render::ColorClass::Red, 8);
  auto first = perception->perceive(image);
  (void)perception->perceive(renderOf(render::ObjectKind::Box, render::ColorClass::Green, 9));
  auto again = perception->perceive(image);
  ASSERT_TRUE(first.ok() && again.ok());
  EXPECT_EQ(first->percentages, again->percentages);
}

TEST(Perception, BadImagesGiveErrorsNamingThem) {
  auto perception = Perception::withShippedModels();
  ASSERT_TRUE(perception.ok());
  auto empty = perception->perceive(cv::Mat(), "camera 0");
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().message.find("camera 0"), std::string::npos);
  auto blank = perception->perceive(cv::Mat(240, 320, CV_8UC3, cv::Scalar(90, 90, 90)), "blank");
  ASSERT_FALSE(blank.ok());
  EXPECT_EQ(blank.error().code, ErrorCode::NoObject);
}

}  // namespace
}  // namespace hybridcat::vision
