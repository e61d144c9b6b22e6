#include "hybridcat/vision/perception.h"

#include <algorithm>
#include <filesystem>
#include <future>
#include <string>

#include "hybridcat/vision/image_input.h"

namespace hybridcat::vision {
namespace {

// What one feature channel made of the object.
struct ChannelAnswer {
  std::vector<float> inputs;
  std::vector<double> percentages;
  std::optional<double> novelty;
  bool by_example = false;
};

}  // namespace

std::vector<double> Percept::featureValues(std::size_t f) const {
  std::vector<double> values = percentages.at(f);
  if (f < unknown_value.size() && unknown_value[f]) {
    const bool is_unknown = unknown[f];
    if (is_unknown) std::fill(values.begin(), values.end(), 0.0);
    values.push_back(is_unknown ? 1.0 : 0.0);
  }
  return values;
}

std::vector<double> Percept::featureValues() const {
  std::vector<double> values;
  for (std::size_t f = 0; f < percentages.size(); ++f) {
    const std::vector<double> feature = featureValues(f);
    values.insert(values.end(), feature.begin(), feature.end());
  }
  return values;
}

std::optional<Error> PerceptionOptions::validate() const {
  if (!(unknown_above > 0.0)) {
    return Error{ErrorCode::InvalidArgument,
                 "the novelty above which an object is unknown must "
                 "be above 0"};
  }
  return segmentation.validate();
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
    if (const learning::NoveltyModel* novelty = channel.classifier.novelty()) {
      const int gives = channel.novelty_extractor ? channel.novelty_extractor->inputCount()
                                                  : channel.extractor->inputCount();
      if (novelty->thresholds().size() != channel.classifier.labels().size()) {
        return Error{ErrorCode::InvalidArgument,
                     name + ": the novelty model's classes are not the classifier's labels"};
      }
      if (gives != novelty->inputCount()) {
        return Error{ErrorCode::InvalidArgument,
                     name + ": the novelty model takes " + std::to_string(novelty->inputCount()) +
                         " inputs, its extractor gives " + std::to_string(gives)};
      }
    }
    std::vector<std::string> characteristics = channel.classifier.labels();
    if (options.unknown_as_value && channel.classifier.novelty() != nullptr) {
      if (std::find(characteristics.begin(), characteristics.end(), kUnknownValue) !=
          characteristics.end()) {
        return Error{ErrorCode::InvalidArgument,
                     name + ": the classifier has a class named 'unknown' already"};
      }
      characteristics.emplace_back(kUnknownValue);
    }
    features.push_back({name, std::move(characteristics)});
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
  std::shared_ptr<const FeatureExtractor> novelty_inputs;
  if (const learning::NoveltyModel* novelty = color.novelty();
      novelty && novelty->inputCount() != color.inputCount()) {
    const auto novelty_colors = colorInputsWithCount(novelty->inputCount());
    if (!novelty_colors) {
      return Error{ErrorCode::InvalidArgument, "color: the novelty model takes " +
                                                   std::to_string(novelty->inputCount()) +
                                                   " inputs, which no color extraction gives"};
    }
    novelty_inputs = std::make_shared<ColorQuarterExtractor>(*novelty_colors);
  }
  channels.push_back(
      {std::make_shared<ColorQuarterExtractor>(inputs), std::move(color), novelty_inputs});
  channels.push_back({std::make_shared<ShapeRatioExtractor>(), std::move(shape), nullptr});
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
  Segmentation segmentation;
  try {
    auto found = segmentObject(*checked, options_.segmentation, name);
    if (!found) return found.error();
    segmentation = std::move(*found);
  } catch (const cv::Exception& e) {
    std::string message(name);
    message += ": segmentation failed: " + e.err;
    return Error{ErrorCode::InvalidInput, message};
  }
  return describe(std::move(segmentation), name);
}

Result<std::vector<Percept>> Perception::perceiveAll(const cv::Mat& image,
                                                     std::string_view name) const {
  auto checked = checkedColorImage(image, name);
  if (!checked) return checked.error();
  std::vector<Segmentation> segmentations;
  try {
    auto found = segmentObjects(*checked, options_.segmentation, name);
    if (!found) return found.error();
    segmentations = std::move(*found);
  } catch (const cv::Exception& e) {
    std::string message(name);
    message += ": segmentation failed: " + e.err;
    return Error{ErrorCode::InvalidInput, message};
  }
  std::vector<Percept> percepts;
  percepts.reserve(segmentations.size());
  for (std::size_t i = 0; i < segmentations.size(); ++i) {
    const std::string object_name = std::string(name) + " object " + std::to_string(i + 1);
    auto percept = describe(std::move(segmentations[i]), object_name);
    if (!percept) return percept.error();
    percepts.push_back(std::move(*percept));
  }
  return percepts;
}

Result<Percept> Perception::describe(Segmentation segmentation, std::string_view name) const {
  Percept percept;
  percept.segmentation = std::move(segmentation);
  // One channel: extract, then classify. Channels share nothing but the read-only segmentation.
  auto run = [&](const FeatureChannel& channel) -> Result<ChannelAnswer> {
    try {
      auto inputs = channel.extractor->extract(percept.segmentation);
      if (!inputs) {
        std::string message(name);
        message += ": " + inputs.error().message;
        return Error{inputs.error().code, message};
      }
      auto classes = channel.classifier.classify(*inputs);
      if (!classes) return classes.error();
      ChannelAnswer answer{std::move(*inputs), std::move(*classes), std::nullopt, false};
      if (const learning::NoveltyModel* model = channel.classifier.novelty()) {
        Result<std::vector<float>> novelty_inputs = answer.inputs;
        if (channel.novelty_extractor) {
          novelty_inputs = channel.novelty_extractor->extract(percept.segmentation);
        }
        if (!novelty_inputs) return novelty_inputs.error();
        auto nearest = model->nearest(*novelty_inputs);
        if (!nearest) return nearest.error();
        answer.novelty = nearest->novelty;
        if (nearest->site) {
          // A site example is nearer than anything the network was trained on: its label is
          // what the user says such an object is.
          std::fill(answer.percentages.begin(), answer.percentages.end(), 0.0);
          answer.percentages.at(static_cast<std::size_t>(nearest->label)) = 1.0;
          answer.by_example = true;
        }
      }
      return answer;
    } catch (const cv::Exception& e) {
      std::string message(name);
      message += ": " + std::string(channel.extractor->name()) + " failed: " + e.err;
      return Error{ErrorCode::InvalidInput, message};
    }
  };
  std::vector<Result<ChannelAnswer>> results;
  if (options_.parallel && channels_.size() > 1) {
    std::vector<std::future<Result<ChannelAnswer>>> pending;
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
    percept.inputs.push_back(std::move(result->inputs));
    percept.percentages.push_back(std::move(result->percentages));
    percept.unknown.push_back(result->novelty && *result->novelty > options_.unknown_above);
    percept.by_example.push_back(result->by_example);
    percept.unknown_value.push_back(options_.unknown_as_value && result->novelty.has_value());
    percept.novelty.push_back(result->novelty);
  }
  return percept;
}

}  // namespace hybridcat::vision
