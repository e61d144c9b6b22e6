#include "hybridcat/vision/perception.h"

#include <filesystem>
#include <future>
#include <string>

#include "hybridcat/vision/image_input.h"

namespace hybridcat::vision {

std::vector<double> Percept::featureValues() const {
  std::vector<double> values;
  for (const auto& feature : percentages)
    values.insert(values.end(), feature.begin(), feature.end());
  return values;
}

Result<Perception> Perception::create(std::vector<FeatureChannel> channels,
                                      const PerceptionOptions& options) {
  if (auto error = options.validate()) return *error;
  if (channels.empty()) return Error{ErrorCode::InvalidArgument, "perception needs a channel"};
  std::vector<Feature> features;
  for (const FeatureChannel& channel : channels) {
    if (!channel.extractor) return Error{ErrorCode::InvalidArgument, "a channel has no extractor"};
    const std::string name(channel.extractor->name());
    if (channel.classifier.feature() != name) {
      return Error{ErrorCode::InvalidArgument, "the " + name + " extractor got a classifier for '" +
                                                   channel.classifier.feature() + "'"};
    }
    if (channel.classifier.inputCount() != channel.extractor->inputCount()) {
      return Error{ErrorCode::InvalidArgument, name + ": the classifier takes " +
                                                   std::to_string(channel.classifier.inputCount()) +
                                                   " inputs, the extractor gives " +
                                                   std::to_string(channel.extractor->inputCount())};
    }
    features.push_back({name, channel.classifier.labels()});
  }
  auto schema = Schema::create(std::move(features));
  if (!schema) return schema.error();
  return Perception(std::move(channels), std::move(*schema), options);
}

Result<Perception> Perception::paper(learning::MlpClassifier color,
                                     learning::MlpClassifier shape,
                                     const PerceptionOptions& options) {
  // The color model says which inputs it was trained on by their number; any other number is
  // refused by create() as a mismatch with the paper's 8.
  const ColorInputs inputs = colorInputsWithCount(color.inputCount()).value_or(ColorInputs::AB);
  std::vector<FeatureChannel> channels;
  channels.push_back({std::make_shared<ColorQuarterExtractor>(inputs), std::move(color)});
  channels.push_back({std::make_shared<ShapeRatioExtractor>(), std::move(shape)});
  return create(std::move(channels), options);
}

Result<Perception> Perception::withShippedModels(const PerceptionOptions& options) {
  auto color =
      learning::MlpClassifier::fromYaml(std::string(shippedColorModel()), "shipped color model");
  if (!color) return color.error();
  auto shape =
      learning::MlpClassifier::fromYaml(std::string(shippedShapeModel()), "shipped shape model");
  if (!shape) return shape.error();
  return paper(std::move(*color), std::move(*shape), options);
}

Result<Perception> Perception::fromModelDirectory(const std::string& directory,
                                                  const PerceptionOptions& options) {
  const std::filesystem::path path(directory);
  auto color = learning::MlpClassifier::load((path / kColorModelFile).string());
  if (!color) return color.error();
  auto shape = learning::MlpClassifier::load((path / kShapeModelFile).string());
  if (!shape) return shape.error();
  return paper(std::move(*color), std::move(*shape), options);
}

Result<Percept> Perception::perceive(const cv::Mat& image, std::string_view name) const {
  auto checked = checkedColorImage(image, name);
  if (!checked) return checked.error();
  Percept percept;
  try {
    auto segmentation = segmentObject(*checked, options_.segmentation, name);
    if (!segmentation) return segmentation.error();
    percept.segmentation = std::move(*segmentation);
  } catch (const cv::Exception& e) {
    std::string message(name);
    message += ": segmentation failed: " + e.err;
    return Error{ErrorCode::InvalidInput, message};
  }
  // One channel: extract, then classify. Channels share nothing but the read-only segmentation.
  auto run = [&](const FeatureChannel& channel)
      -> Result<std::pair<std::vector<float>, std::vector<double>>> {
    try {
      auto inputs = channel.extractor->extract(percept.segmentation);
      if (!inputs) {
        std::string message(name);
        message += ": " + inputs.error().message;
        return Error{inputs.error().code, message};
      }
      auto classes = channel.classifier.classify(*inputs);
      if (!classes) return classes.error();
      return std::pair{std::move(*inputs), std::move(*classes)};
    } catch (const cv::Exception& e) {
      std::string message(name);
      message += ": " + std::string(channel.extractor->name()) + " failed: " + e.err;
      return Error{ErrorCode::InvalidInput, message};
    }
  };
  std::vector<Result<std::pair<std::vector<float>, std::vector<double>>>> results;
  if (options_.parallel && channels_.size() > 1) {
    std::vector<std::future<Result<std::pair<std::vector<float>, std::vector<double>>>>> pending;
    for (std::size_t c = 1; c < channels_.size(); ++c) {
      pending.push_back(std::async(std::launch::async, run, std::cref(channels_[c])));
    }
    results.push_back(run(channels_[0]));
    for (auto& future : pending) results.push_back(future.get());
  } else {
    for (const FeatureChannel& channel : channels_) results.push_back(run(channel));
  }
  for (auto& result : results) {
    if (!result) return result.error();
    percept.inputs.push_back(std::move(result->first));
    percept.percentages.push_back(std::move(result->second));
  }
  return percept;
}

}  // namespace hybridcat::vision
