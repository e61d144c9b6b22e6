#include "hybridcat/learning/novelty_model.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "hybridcat/learning/mlp_classifier.h"

namespace hybridcat::learning {
namespace {

// Two classes in 2-D: a tight one around (0, 0) and a loose one around (80, 0), 200 points
// each, drawn on a fixed seed; spread like the colors' a and b, to which thinning is scaled.
struct Clusters {
  cv::Mat inputs;
  std::vector<int> labels;
};

Clusters clusters() {
  cv::RNG rng(3);
  Clusters c;
  c.inputs.create(400, 2, CV_32F);
  for (int i = 0; i < 400; ++i) {
    const int label = i % 2;
    const double spread = label == 0 ? 2.0 : 12.0;
    c.inputs.at<float>(i, 0) = static_cast<float>(80.0 * label + rng.gaussian(spread));
    c.inputs.at<float>(i, 1) = static_cast<float>(rng.gaussian(spread));
    c.labels.push_back(label);
  }
  return c;
}

cv::Mat identity2() { return cv::Mat::eye(2, 2, CV_32F); }

NoveltyModel fitted(const NoveltyOptions& options = {}) {
  const Clusters c = clusters();
  auto model = NoveltyModel::fit(c.inputs, c.labels, {}, 2, identity2(), options);
  EXPECT_TRUE(model.ok()) << model.error().message;
  return std::move(model).value();
}

double noveltyAt(const NoveltyModel& model, float x, float y) {
  const float point[2] = {x, y};
  auto novelty = model.novelty(point);
  EXPECT_TRUE(novelty.ok()) << novelty.error().message;
  return novelty.ok() ? *novelty : std::numeric_limits<double>::quiet_NaN();
}

TEST(NoveltyModel, InputsLikeTheTrainingDataAreNotNovelAndFarOnesAre) {
  const NoveltyModel model = fitted();
  EXPECT_LT(noveltyAt(model, 0.4f, 0.4f), 1.0);
  EXPECT_LT(noveltyAt(model, 82.0f, -4.0f), 1.0);
  EXPECT_GT(noveltyAt(model, 40.0f, 0.0f), 1.0);  // between the classes
  EXPECT_GT(noveltyAt(model, 0.0f, 160.0f), 1.0);
}

TEST(NoveltyModel, EachClassKeepsItsOwnThreshold) {
  const NoveltyModel model = fitted();
  ASSERT_EQ(model.thresholds().size(), 2u);
  // The loose class's points lie farther apart, so it allows a larger distance.
  EXPECT_GT(model.thresholds()[1], 2.0 * model.thresholds()[0]);
  // A point at the same distance beside each class: novel beside the tight one only.
  const double gap = 2.0 * model.thresholds()[0];
  EXPECT_GT(noveltyAt(model, static_cast<float>(-8.0 - gap), 0.0f), 1.0);
  EXPECT_LT(noveltyAt(model, 80.0f, 0.0f), 1.0);
}

TEST(NoveltyModel, AHigherQuantileAllowsALargerDistance) {
  double previous = 0.0;
  for (double quantile : {0.5, 0.9, 1.0}) {
    NoveltyOptions options;
    options.quantile = quantile;
    options.thinning = 0.0;
    const NoveltyModel model = fitted(options);
    EXPECT_EQ(model.pointCount(), 400u);
    EXPECT_DOUBLE_EQ(model.quantile(), quantile);
    EXPECT_GT(model.thresholds()[0], previous) << quantile;
    previous = model.thresholds()[0];
  }
}

TEST(NoveltyModel, ThinningKeepsFewerPointsAndTheSameAnswers) {
  NoveltyOptions all;
  all.thinning = 0.0;
  const NoveltyModel full = fitted(all);
  const NoveltyModel thin = fitted();
  EXPECT_LT(thin.pointCount(), full.pointCount());
  for (float x : {0.0f, 12.0f, 40.0f, 80.0f, 120.0f}) {
    EXPECT_EQ(noveltyAt(full, x, 0.0f) > 1.0, noveltyAt(thin, x, 0.0f) > 1.0) << x;
  }
}

TEST(NoveltyModel, ViewsOfOneObjectAreNotEachOthersNeighbours) {
  // Every point twice, as two segmentations of one object would give: without groups each has
  // its twin at distance 0 and the thresholds collapse.
  const Clusters c = clusters();
  cv::Mat twice;
  cv::vconcat(c.inputs, c.inputs, twice);
  std::vector<int> labels = c.labels;
  labels.insert(labels.end(), c.labels.begin(), c.labels.end());
  std::vector<int> groups;
  for (int i = 0; i < 800; ++i) groups.push_back(i % 400);
  NoveltyOptions options;
  options.thinning = 0.0;
  auto grouped = NoveltyModel::fit(twice, labels, groups, 2, identity2(), options);
  auto ungrouped = NoveltyModel::fit(twice, labels, {}, 2, identity2(), options);
  ASSERT_TRUE(grouped.ok() && ungrouped.ok());
  EXPECT_NEAR(grouped->thresholds()[0], fitted(options).thresholds()[0], 1e-9);
  EXPECT_LT(ungrouped->thresholds()[0], 1e-3);
}

TEST(NoveltyModel, TheProjectionChoosesTheSpace) {
  // Only the first input counts: a far second input is not novel.
  const Clusters c = clusters();
  cv::Mat first = (cv::Mat_<float>(1, 2) << 1.0f, 0.0f);
  auto model = NoveltyModel::fit(c.inputs, c.labels, {}, 2, first, {});
  ASSERT_TRUE(model.ok()) << model.error().message;
  EXPECT_EQ(model->inputCount(), 2);
  EXPECT_LT(noveltyAt(*model, 0.0f, 500.0f), 1.0);
  EXPECT_GT(noveltyAt(*model, 40.0f, 0.0f), 1.0);
}

TEST(NoveltyModel, BadInputIsRefused) {
  const Clusters c = clusters();
  EXPECT_FALSE(NoveltyModel::fit(c.inputs, c.labels, {}, 1, identity2(), {}).ok());  // label 1
  EXPECT_FALSE(NoveltyModel::fit(c.inputs, {1, 0}, {}, 2, identity2(), {}).ok());
  EXPECT_FALSE(NoveltyModel::fit(c.inputs, c.labels, {}, 2, cv::Mat::eye(3, 3, CV_32F), {}).ok());
  EXPECT_FALSE(NoveltyModel::fit(c.inputs, c.labels, {}, 2, cv::Mat::ones(17, 2, CV_32F), {}).ok());
  NoveltyOptions bad;
  bad.quantile = 0.0;
  EXPECT_FALSE(NoveltyModel::fit(c.inputs, c.labels, {}, 2, identity2(), bad).ok());
  const NoveltyModel model = fitted();
  const float one[1] = {0.0f};
  EXPECT_EQ(model.novelty(one).error().code, ErrorCode::InvalidInput);
  const float nan[2] = {std::numeric_limits<float>::quiet_NaN(), 0.0f};
  EXPECT_EQ(model.novelty(nan).error().code, ErrorCode::InvalidInput);
}

TEST(NoveltyModel, ASavedModelReadsBackTheSame) {
  const NoveltyModel model = fitted();
  cv::FileStorage out(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  model.write(out, "novelty");
  const std::string yaml = out.releaseAndGetString();
  cv::FileStorage in(yaml, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  auto read = NoveltyModel::read(in["novelty"]);
  ASSERT_TRUE(read.ok()) << read.error().message;
  EXPECT_EQ(read->pointCount(), model.pointCount());
  EXPECT_EQ(read->thresholds(), model.thresholds());
  for (float x : {0.0f, 20.0f, 80.0f}) {
    EXPECT_EQ(noveltyAt(*read, x, 1.0f), noveltyAt(model, x, 1.0f));
  }
}

TEST(NoveltyModel, ADamagedNodeIsRefusedWithTheReason) {
  const NoveltyModel model = fitted();
  cv::FileStorage out(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  model.write(out, "novelty");
  std::string yaml = out.releaseAndGetString();
  const auto at = yaml.find("quantile:");
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, yaml.find('\n', at) - at, "quantile: 2.");
  cv::FileStorage in(yaml, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  auto read = NoveltyModel::read(in["novelty"]);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().message.find("quantile"), std::string::npos) << read.error().message;
}

TEST(NoveltyModel, SiteExamplesAnswerForTheirNeighbourhood) {
  NoveltyModel model = fitted();
  // Between the classes, where nothing was trained: novel, until a site example says what it
  // is.
  const float between[2] = {40.0f, 0.0f};
  ASSERT_GT(model.novelty(between).value(), 1.0);
  cv::Mat example = (cv::Mat_<float>(1, 2) << 40.0f, 1.0f);
  ASSERT_TRUE(model.addSiteExamples(example, {1}, 1.0).ok());
  EXPECT_EQ(model.siteExampleCount(), 1u);
  auto nearest = model.nearest(between);
  ASSERT_TRUE(nearest.ok());
  EXPECT_TRUE(nearest->site);
  EXPECT_EQ(nearest->label, 1);
  EXPECT_LT(nearest->novelty, 1.0);
  // Far from it the training points answer as before.
  auto tight = model.nearest(std::array<float, 2>{0.0f, 0.0f});
  ASSERT_TRUE(tight.ok());
  EXPECT_FALSE(tight->site);
  EXPECT_EQ(tight->label, 0);
  // A scale below 1 lets the example win where a training point is a little nearer.
  NoveltyModel scaled = fitted();
  cv::Mat near_tight = (cv::Mat_<float>(1, 2) << 9.0f, 0.0f);
  ASSERT_TRUE(scaled.addSiteExamples(near_tight, {1}, 0.5).ok());
  const float probe[2] = {7.5f, 0.0f};  // about 2 beyond the tight class, 1.5 from the example
  EXPECT_TRUE(scaled.nearest(probe)->site);
  EXPECT_FALSE(scaled.addSiteExamples(near_tight, {2}, 0.5).ok());  // no class 2
  EXPECT_FALSE(scaled.addSiteExamples(near_tight, {1}, 0.0).ok());
  // Written and read back with its examples and scale.
  cv::FileStorage out(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  scaled.write(out, "novelty");
  cv::FileStorage in(out.releaseAndGetString(), cv::FileStorage::READ | cv::FileStorage::MEMORY);
  auto read = NoveltyModel::read(in["novelty"]);
  ASSERT_TRUE(read.ok()) << read.error().message;
  EXPECT_EQ(read->siteExampleCount(), 1u);
  EXPECT_EQ(read->siteScale(), 0.5);
  EXPECT_TRUE(read->nearest(probe)->site);
}

TEST(NoveltyModel, AClassifierKeepsItsNoveltyModelInItsFile) {
  const Clusters c = clusters();
  MlpOptions options;
  options.hidden_nodes = 3;
  auto classifier = MlpClassifier::train("toy", {"a", "b"}, c.inputs, c.labels, options);
  ASSERT_TRUE(classifier.ok());
  EXPECT_EQ(classifier->novelty(), nullptr);
  classifier->setNovelty(fitted());
  auto read = MlpClassifier::fromYaml(classifier->toYaml(), "toy");
  ASSERT_TRUE(read.ok()) << read.error().message;
  ASSERT_NE(read->novelty(), nullptr);
  EXPECT_EQ(read->novelty()->thresholds(), classifier->novelty()->thresholds());
  // A novelty model of another number of classes than the labels is refused.
  auto three = MlpClassifier::train("toy", {"a", "b", "c"}, c.inputs, c.labels, options);
  ASSERT_TRUE(three.ok());
  three->setNovelty(fitted());
  auto mismatched = MlpClassifier::fromYaml(three->toYaml(), "three");
  ASSERT_FALSE(mismatched.ok());
  EXPECT_NE(mismatched.error().message.find("novelty"), std::string::npos);
}

TEST(NoveltyModel, AClassOfExamplesOnlyReachesAsFarAsItsPicturesLieApart) {
  NoveltyModel model = fitted();
  const double tight = model.thresholds()[0];
  const int named = model.addClass(tight).value();
  ASSERT_EQ(named, 2);
  // Three pictures far from both clusters, 10 apart, each in two nearly equal views.
  cv::Mat examples =
      (cv::Mat_<float>(6, 2) << 0, 200, 0.1f, 200, 10, 200, 10.1f, 200, 20, 200, 20.1f, 200);
  ASSERT_TRUE(model.addSiteExamples(examples, {2, 2, 2, 2, 2, 2}, 0.5, {0, 0, 1, 1, 2, 2}).ok());
  // The threshold is half (the site scale) of the distance to the nearest other picture: 10.
  EXPECT_NEAR(model.thresholds()[2], 0.5 * 10.0, 0.01);
  const std::array<float, 2> between{5, 203};
  const auto found = model.nearest(between).value();
  EXPECT_EQ(found.label, 2);
  EXPECT_TRUE(found.site);
  EXPECT_LT(found.novelty, 1.0);
  const std::array<float, 2> far{60, 200};
  EXPECT_GT(model.nearest(far)->novelty, 1.0);
  // A class the training points hold keeps its threshold.
  EXPECT_EQ(model.thresholds()[0], tight);
  EXPECT_FALSE(model.addClass(0.0).ok());
}

TEST(NoveltyModel, ANamedClassIsAnsweredByItsExamplesAndKeptInTheFile) {
  const Clusters c = clusters();
  MlpOptions options;
  options.hidden_nodes = 3;
  auto classifier = MlpClassifier::train("toy", {"a", "b"}, c.inputs, c.labels, options).value();
  EXPECT_FALSE(classifier.addExampleClass("c").ok());  // no novelty model to hold it
  classifier.setNovelty(fitted());
  EXPECT_FALSE(classifier.addExampleClass("a").ok());
  EXPECT_FALSE(classifier.addExampleClass("unknown").ok());
  EXPECT_FALSE(classifier.addExampleClass("light blue").ok());
  EXPECT_FALSE(classifier.addExampleClass("sky\"blue").ok());
  ASSERT_EQ(classifier.addExampleClass("c").value(), 2);
  EXPECT_EQ(classifier.labels(), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(classifier.networkClassCount(), 2u);
  const std::array<float, 2> input{0, 0};
  const auto percentages = classifier.classify(input).value();
  ASSERT_EQ(percentages.size(), 3u);
  EXPECT_EQ(percentages[2], 0.0);  // the network has no output for it
  EXPECT_NEAR(percentages[0] + percentages[1], 1.0, 1e-9);
  auto read = MlpClassifier::fromYaml(classifier.toYaml(), "named");
  ASSERT_TRUE(read.ok()) << read.error().message;
  EXPECT_EQ(read->labels(), classifier.labels());
  EXPECT_EQ(read->networkClassCount(), 2u);
  EXPECT_EQ(read->novelty()->thresholds().size(), 3u);
  EXPECT_EQ(read->classify(input).value(), percentages);
  // A model without a named class writes no example_labels node.
  auto plain = MlpClassifier::train("toy", {"a", "b"}, c.inputs, c.labels, options).value();
  EXPECT_EQ(plain.toYaml().find("example_labels"), std::string::npos);
}

}  // namespace
}  // namespace hybridcat::learning
