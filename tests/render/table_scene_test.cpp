#include "hybridcat/render/table_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "hybridcat/render/dataset.h"

namespace hybridcat::render {
namespace {

TableSceneOptions smallTables() {
  TableSceneOptions options;
  options.scene.width = 320;
  options.scene.height = 240;
  return options;
}

cv::Mat filled(const SceneSpec& spec) {
  std::vector<cv::Point> polygon;
  for (const cv::Point2d& p : objectOutline(spec)) polygon.emplace_back(cvRound(p.x), cvRound(p.y));
  cv::Mat mask = cv::Mat::zeros(spec.height, spec.width, CV_8U);
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{polygon}, cv::Scalar(255));
  return mask;
}

TEST(TableScene, OneObjectOnItsOwnTableIsTheSingleObjectRender) {
  const SceneSpec spec = datasetScene(kHeldOutSeed, 5, SceneOptions{});
  const RenderedScene alone = renderScene(spec);
  const RenderedObjects table = renderObjects(spec, {spec});
  ASSERT_EQ(table.masks.size(), 1u);
  EXPECT_EQ(cv::norm(alone.image, table.image, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::countNonZero(alone.mask != table.masks[0]), 0);
}

TEST(TableScene, ScenesAreReproducibleAndHoldTheAskedNumberOfObjects) {
  TableSceneOptions options = smallTables();
  options.min_objects = 2;
  options.max_objects = 5;
  for (std::size_t i = 0; i < 12; ++i) {
    const TableSceneSpec spec = tableDatasetScene(kHeldOutSeed, i, options);
    EXPECT_LE(spec.objects.size(), 5u);
    EXPECT_GE(spec.objects.size(), 1u);  // fewer than asked only when no place is free
    EXPECT_EQ(spec.placements.size(), spec.objects.size());
    const RenderedObjects once = renderTableScene(spec);
    const RenderedObjects again = renderTableScene(tableDatasetScene(kHeldOutSeed, i, options));
    EXPECT_EQ(cv::norm(once.image, again.image, cv::NORM_INF), 0.0) << "scene " << i;
  }
}

TEST(TableScene, PlacementsAreWhatTheySay) {
  TableSceneOptions options = smallTables();
  options.touching_rate = 0.4;
  options.occluding_rate = 0.3;
  std::size_t seen[3] = {0, 0, 0};
  for (std::size_t i = 0; i < 40; ++i) {
    const TableSceneSpec spec = tableDatasetScene(11, i, options);
    const RenderedObjects rendered = renderTableScene(spec);
    for (std::size_t k = 0; k < spec.objects.size(); ++k) {
      ++seen[static_cast<int>(spec.placements[k])];
      const cv::Mat own = filled(spec.objects[k]);
      // What is visible of an object is never hidden by more than max_hidden.
      EXPECT_GE(cv::countNonZero(rendered.masks[k]),
                (1.0 - options.max_hidden) * cv::countNonZero(own) - 40)
          << "scene " << i << " object " << k;
      // Visible masks never overlap.
      for (std::size_t j = 0; j < k; ++j) {
        EXPECT_EQ(cv::countNonZero(rendered.masks[j] & rendered.masks[k]), 0);
      }
      if (k == 0) continue;
      cv::Mat earlier = cv::Mat::zeros(own.size(), CV_8U);
      double most_hidden = 0.0;  // the largest share of an earlier object this one covers
      for (std::size_t j = 0; j < k; ++j) {
        const cv::Mat other = filled(spec.objects[j]);
        earlier |= other;
        most_hidden = std::max(most_hidden, static_cast<double>(cv::countNonZero(own & other)) /
                                                cv::countNonZero(other));
      }
      cv::Mat grown;
      cv::dilate(own, grown, cv::Mat(), cv::Point(-1, -1), 2);
      const int overlap = cv::countNonZero(own & earlier);
      switch (spec.placements[k]) {
        case Placement::Apart:
          EXPECT_EQ(cv::countNonZero(grown & earlier), 0) << "scene " << i << " object " << k;
          break;
        case Placement::Touching:
          EXPECT_GT(cv::countNonZero(grown & earlier), 0) << "scene " << i << " object " << k;
          EXPECT_LT(overlap, 0.03 * cv::countNonZero(own)) << "scene " << i << " object " << k;
          break;
        case Placement::Occluding:
          // It hides at least 8 percent of the object it lies on (less the outline's pixels).
          EXPECT_GT(most_hidden, 0.06) << "scene " << i << " object " << k;
          break;
      }
    }
  }
  EXPECT_GT(seen[0], 0u);
  EXPECT_GT(seen[1], 0u);
  EXPECT_GT(seen[2], 0u);
}

TEST(TableScene, BadOptionsAreRefused) {
  TableSceneOptions options;
  options.min_objects = 0;
  EXPECT_TRUE(options.validate().has_value());
  options.min_objects = 3;
  options.max_objects = 2;
  EXPECT_TRUE(options.validate().has_value());
  options.max_objects = 17;
  EXPECT_TRUE(options.validate().has_value());
  options.max_objects = 8;
  options.max_hidden = 0.9;
  EXPECT_TRUE(options.validate().has_value());
  options.max_hidden = 0.3;
  EXPECT_FALSE(options.validate().has_value());
}

}  // namespace
}  // namespace hybridcat::render
