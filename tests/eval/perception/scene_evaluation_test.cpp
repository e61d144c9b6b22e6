#include "hybridcat/eval/perception/scene_evaluation.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace hybridcat::eval::perception
