#include "hybridcat/learning/mlp_classifier.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <numeric>

namespace hybridcat::learning {
namespace {

// Three well separated clusters in 2-D, far from the origin so the scaler matters.
void clusters(cv::Mat& inputs, std::vector<int>& labels) {
  cv::RNG rng(1);
  inputs.create(90, 2, CV_32F);
  labels.clear();
  const float centres[3][2] = {{100, 200}, {140, 200}, {120, 240}};
  for (int i = 0; i < 90; ++i) {
    const int c = i % 3;
    inputs.at<float>(i, 0) = centres[c][0] + static_cast<float>(rng.gaussian(3));
    inputs.at<float>(i, 1) = centres[c][1] + static_cast<float>(rng.gaussian(3));
    labels.push_back(c);
  }
}

MlpClassifier trained() {
  cv::Mat inputs;
  std::vector<int> labels;
  clusters(inputs, labels);
  MlpOptions options;
  options.hidden_nodes = 4;
  auto model = MlpClassifier::train("toy", {"a", "b", "c"}, inputs, labels, options);
  EXPECT_TRUE(model.ok()) << model.error().message;
  return std::move(model).value();
}

TEST(MlpClassifier, LearnsSeparableClassesAsPercentages) {
  const MlpClassifier model = trained();
  const float points[3][2] = {{100, 200}, {140, 200}, {120, 240}};
  for (std::size_t c = 0; c < 3; ++c) {
    auto p = model.classify(points[c]);
    ASSERT_TRUE(p.ok());
    EXPECT_NEAR(std::accumulate(p->begin(), p->end(), 0.0), 1.0, 1e-9);
    for (double v : *p) EXPECT_TRUE(v >= 0.0 && v <= 1.0);
    EXPECT_GT((*p)[c], 0.8) << "class " << c;
  }
}

TEST(MlpClassifier, TrainingIsDeterministic) { EXPECT_EQ(trained().toYaml(), trained().toYaml()); }

TEST(MlpClassifier, SaveLoadRoundTripGivesTheSameOutputs) {
  const MlpClassifier model = trained();
  const auto path = std::filesystem::temp_directory_path() / "hybridcat_mlp_round_trip.yml";
  ASSERT_TRUE(model.save(path.string()).ok());
  auto loaded = MlpClassifier::load(path.string());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->labels(), model.labels());
  EXPECT_EQ(loaded->feature(), "toy");
  EXPECT_EQ(loaded->hiddenNodes(), 4);
  const float point[2] = {118, 215};
  EXPECT_EQ(*loaded->classify(point), *model.classify(point));
  EXPECT_EQ(loaded->toYaml(), model.toYaml());
}

TEST(MlpClassifier, KeepsItsProvenanceAndLoadsWithoutOne) {
  MlpClassifier model = trained();
  EXPECT_TRUE(model.provenance().empty());
  EXPECT_EQ(model.toYaml().find("provenance"), std::string::npos);
  model.setProvenance("toy clusters: seed 1, 90 points");
  auto loaded = MlpClassifier::fromYaml(model.toYaml(), "with provenance");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->provenance(), "toy clusters: seed 1, 90 points");
  EXPECT_EQ(loaded->toYaml(), model.toYaml());
}

TEST(MlpClassifier, RefusesWrongInputs) {
  const MlpClassifier model = trained();
  const float three[3] = {1, 2, 3};
  auto wrong_length = model.classify(three);
  ASSERT_FALSE(wrong_length.ok());
  EXPECT_EQ(wrong_length.error().code, ErrorCode::InvalidInput);
  const float nan[2] = {1, std::numeric_limits<float>::quiet_NaN()};
  EXPECT_FALSE(model.classify(nan).ok());
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(MlpClassifier, RefusesDamagedModels) {
  const std::string good = trained().toYaml();
  EXPECT_TRUE(MlpClassifier::fromYaml(good, "good").ok());
  EXPECT_FALSE(MlpClassifier::fromYaml("", "empty").ok());
  EXPECT_FALSE(MlpClassifier::fromYaml("%YAML:1.0\n---\nfoo: [1, 2\n", "broken").ok());
  auto other_format = MlpClassifier::fromYaml(replaced(good, "hybridcat-mlp", "other"), "f");
  ASSERT_FALSE(other_format.ok());
  EXPECT_EQ(other_format.error().code, ErrorCode::Unsupported);
  auto newer = MlpClassifier::fromYaml(replaced(good, "version: 1", "version: 9"), "newer");
  ASSERT_FALSE(newer.ok());
  EXPECT_NE(newer.error().message.find("version 9"), std::string::npos);
  // A label map that no longer matches the output layer.
  auto fewer = MlpClassifier::fromYaml(replaced(good, "   - c\n", ""), "fewer");
  ASSERT_FALSE(fewer.ok());
  EXPECT_NE(fewer.error().message.find("layer sizes"), std::string::npos);
  // The network node gone: OpenCV would still build an object from it.
  const auto network = good.find("network:");
  ASSERT_NE(network, std::string::npos);
  auto headless = MlpClassifier::fromYaml(good.substr(0, network), "headless");
  ASSERT_FALSE(headless.ok());
  EXPECT_NE(headless.error().message.find("network node is missing"), std::string::npos)
      << headless.error().message;
}

TEST(MlpClassifier, LoadNamesAMissingFile) {
  auto missing = MlpClassifier::load("/nonexistent/model.yml");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::IoError);
  EXPECT_NE(missing.error().message.find("/nonexistent/model.yml"), std::string::npos);
}

}  // namespace
}  // namespace hybridcat::learning
