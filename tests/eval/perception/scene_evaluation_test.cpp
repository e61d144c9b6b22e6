#include "hybridcat/eval/perception/scene_evaluation.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

namespace hybridcat::eval::perception {
namespace {

vision::Perception shipped(const vision::SegmentationOptions& segmentation) {
  vision::PerceptionOptions options;
  options.segmentation = segmentation;
  auto perception = vision::Perception::withShippedModels(options);
  EXPECT_TRUE(perception.ok());
  return std::move(*perception);
}

SceneEvaluationOptions smallTables(std::size_t scenes) {
  SceneEvaluationOptions options;
  options.scenes = scenes;
  options.table.scene.width = 320;
  options.table.scene.height = 240;
  options.table.max_objects = 5;
  options.threads = 2;
  return options;
}

TEST(SceneEvaluation, TalliesAddUpAndMostObjectsAreFoundAndNamedRight) {
  vision::SegmentationOptions fast;
  fast.mode = vision::SegmentationMode::Fast;
  const SceneEvaluation result = evaluateScenes(shipped(fast), smallTables(16));
  const DetectionTally all = result.tally();
  ASSERT_GT(all.objects, 16u);
  EXPECT_EQ(all.found + all.merged + all.partial + all.missed, all.objects);
  std::size_t by_placement = 0;
  for (auto placement :
       {render::Placement::Apart, render::Placement::Touching, render::Placement::Occluding}) {
    by_placement += result.tally(placement).objects;
  }
  EXPECT_EQ(by_placement, all.objects);
  for (const SceneObjectAnswer& answer : result.answers) {
    EXPECT_EQ(answer.found, answer.miss == Miss::None);
    if (answer.found) {
      EXPECT_GE(answer.iou, 0.5);
    }
  }
  EXPECT_LE(result.false_detections, result.detections);
  // Floors well under what docs/perception.md measures, so that a broken step shows.
  EXPECT_GT(result.precision(), 0.85);
  EXPECT_GT(all.recall(), 0.8);
  EXPECT_GT(all.colorAccuracy(), 0.9);
  EXPECT_GT(all.shapeAccuracy(), 0.85);
}

TEST(SceneEvaluation, SplittingFindsTouchingObjectsThatOneRegionPerPileMerges) {
  SceneEvaluationOptions options = smallTables(16);
  options.table.min_objects = 3;
  options.table.touching_rate = 1.0;  // every object after the first against another
  vision::SegmentationOptions split;
  split.mode = vision::SegmentationMode::Fast;
  vision::SegmentationOptions never = split;
  never.split_ratio = 0.01;
  never.color_split = 0.0;
  never.concavity_split = 0.0;
  const DetectionTally with_split = evaluateScenes(shipped(split), options).tally();
  const DetectionTally without = evaluateScenes(shipped(never), options).tally();
  EXPECT_GT(without.merged, with_split.merged + 5);
  EXPECT_GT(with_split.recall(), without.recall() + 0.1);
}

TEST(SceneEvaluation, LabeledPicturesOfTheRenderedTablesGiveTheSameAnswers) {
  vision::SegmentationOptions fast;
  fast.mode = vision::SegmentationMode::Fast;
  const vision::Perception perception = shipped(fast);
  const SceneEvaluationOptions options = smallTables(6);
  const SceneEvaluation rendered = evaluateScenes(perception, options);
  // The same tables written as a person's labeled pictures would be: PNG, one mask an object.
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "hybridcat_labeled_scenes_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::vector<io::LabelRow> rows;
  for (std::size_t i = 0; i < options.scenes; ++i) {
    const auto spec = render::tableDatasetScene(options.seed, i, options.table);
    const auto scene = render::renderTableScene(spec);
    const std::string picture = (dir / ("table_" + std::to_string(i) + ".png")).string();
    ASSERT_TRUE(cv::imwrite(picture, scene.image));
    for (std::size_t k = 0; k < scene.masks.size(); ++k) {
      const std::string mask =
          (dir / ("table_" + std::to_string(i) + "_" + std::to_string(k) + ".png")).string();
      ASSERT_TRUE(cv::imwrite(mask, scene.masks[k]));
      rows.push_back({picture, std::string(render::toString(spec.objects[k].color)),
                      std::string(render::shapeClassOf(spec.objects[k].kind)), mask, "",
                      std::string(render::toString(spec.placements[k]))});
    }
  }
  const auto scenes = labeledScenes(rows).value();
  ASSERT_EQ(scenes.size(), options.scenes);
  const SceneEvaluation labeled =
      evaluateLabeledScenes(perception, scenes, options.min_iou, 2).value();
  EXPECT_EQ(labeled.detections, rendered.detections);
  EXPECT_EQ(labeled.false_detections, rendered.false_detections);
  EXPECT_EQ(labeled.scenes_with_errors, rendered.scenes_with_errors);
  ASSERT_EQ(labeled.answers.size(), rendered.answers.size());
  for (std::size_t i = 0; i < labeled.answers.size(); ++i) {
    const SceneObjectAnswer& a = labeled.answers[i];
    const SceneObjectAnswer& b = rendered.answers[i];
    EXPECT_EQ(a.found, b.found) << i;
    EXPECT_EQ(a.miss, b.miss) << i;
    EXPECT_DOUBLE_EQ(a.iou, b.iou) << i;
    EXPECT_EQ(a.answer_color, b.answer_color) << i;
    EXPECT_EQ(a.answer_shape, b.answer_shape) << i;
    EXPECT_EQ(a.placement, b.placement) << i;
  }
}

TEST(SceneEvaluation, LabeledPicturesNeedMasksOfTheirSizeAndKnownPlacements) {
  const std::vector<io::LabelRow> no_mask{{"a.png", "red", "circular", "", "", ""}};
  auto refused = labeledScenes(no_mask);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("a.png: an object without a mask"), std::string::npos);
  const std::vector<io::LabelRow> placed{{"a.png", "red", "circular", "m.png", "", "beside"}};
  EXPECT_FALSE(labeledScenes(placed).ok());
  // A mask of another size than its picture is named.
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "hybridcat_labeled_scenes_sizes";
  std::filesystem::create_directories(dir);
  ASSERT_TRUE(cv::imwrite((dir / "a.png").string(), cv::Mat(60, 80, CV_8UC3, cv::Scalar(90))));
  ASSERT_TRUE(cv::imwrite((dir / "m.png").string(), cv::Mat(30, 40, CV_8U, cv::Scalar(255))));
  const std::vector<io::LabelRow> rows{
      {(dir / "a.png").string(), "red", "circular", (dir / "m.png").string(), "", "apart"}};
  vision::SegmentationOptions fast;
  fast.mode = vision::SegmentationMode::Fast;
  auto evaluated = evaluateLabeledScenes(shipped(fast), labeledScenes(rows).value(), 0.5, 1);
  ASSERT_FALSE(evaluated.ok());
  EXPECT_NE(evaluated.error().message.find("m.png: the mask is not the size of"),
            std::string::npos);
}

}  // namespace
}  // namespace hybridcat::eval::perception
