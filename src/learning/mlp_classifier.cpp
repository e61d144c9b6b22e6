#include "hybridcat/learning/mlp_classifier.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace hybridcat::learning {
namespace {

constexpr const char* kFormat = "hybridcat-mlp";
constexpr int kVersion = 1;

// OpenCV's training parallelises over samples and sums gradients in completion order, so
// bit-for-bit reproducible models need one thread while training.
class SingleThreaded {
 public:
  SingleThreaded() : previous_(cv::getNumThreads()) { cv::setNumThreads(1); }
  ~SingleThreaded() { cv::setNumThreads(previous_); }
  SingleThreaded(const SingleThreaded&) = delete;
  SingleThreaded& operator=(const SingleThreaded&) = delete;

 private:
  int previous_;
};

cv::Ptr<cv::ml::ANN_MLP> makeNetwork(int inputs, int hidden, int outputs, const MlpOptions& o) {
  auto network = cv::ml::ANN_MLP::create();
  network->setLayerSizes(std::vector<int>{inputs, hidden, outputs});
  // Both activation parameters explicitly: the defaults (0, 0) mean alpha 2/3, beta 1.7159,
  // whose output range would not match the targets.
  network->setActivationFunction(cv::ml::ANN_MLP::SIGMOID_SYM, 1.0, 1.0);
  network->setTrainMethod(cv::ml::ANN_MLP::RPROP);
  network->setRpropDW0(0.1);
  network->setRpropDWPlus(1.2);
  network->setRpropDWMinus(0.5);
  network->setRpropDWMin(static_cast<double>(FLT_EPSILON));
  network->setRpropDWMax(50.0);
  network->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS,
                                            o.max_iterations, o.epsilon));
  return network;
}

}  // namespace

std::optional<Error> MlpOptions::validate() const {
  if (hidden_nodes < 1) return Error{ErrorCode::InvalidArgument, "hidden_nodes must be >= 1"};
  if (max_iterations < 1) return Error{ErrorCode::InvalidArgument, "max_iterations must be >= 1"};
  if (!(epsilon >= 0)) return Error{ErrorCode::InvalidArgument, "epsilon must be >= 0"};
  if (!(target > 0 && target < 1)) {
    return Error{ErrorCode::InvalidArgument, "target must be in (0, 1)"};
  }
  return std::nullopt;
}

Result<MlpClassifier> MlpClassifier::train(std::string feature,
                                           std::vector<std::string> label_names,
                                           const cv::Mat& inputs,
                                           const std::vector<int>& labels,
                                           const MlpOptions& options) {
  if (auto error = options.validate()) return *error;
  const int classes = static_cast<int>(label_names.size());
  if (classes < 2) return Error{ErrorCode::InvalidArgument, feature + ": need at least 2 classes"};
  if (inputs.empty() || inputs.type() != CV_32F || inputs.rows != static_cast<int>(labels.size())) {
    return Error{ErrorCode::InvalidArgument,
                 feature + ": inputs must be N x D CV_32F with one label per row"};
  }
  if (!cv::checkRange(inputs)) {
    return Error{ErrorCode::InvalidInput, feature + ": training inputs hold NaN or infinity"};
  }
  cv::Mat targets(inputs.rows, classes, CV_32F, cv::Scalar(-options.target));
  for (int r = 0; r < inputs.rows; ++r) {
    const int label = labels[static_cast<std::size_t>(r)];
    if (label < 0 || label >= classes) {
      return Error{ErrorCode::InvalidArgument, feature + ": label out of range"};
    }
    targets.at<float>(r, label) = static_cast<float>(options.target);
  }
  MlpClassifier model;
  model.feature_ = std::move(feature);
  model.labels_ = std::move(label_names);
  model.scaler_ = StandardScaler::fit(inputs);
  model.hidden_nodes_ = options.hidden_nodes;
  model.target_ = options.target;
  model.network_ = makeNetwork(inputs.cols, options.hidden_nodes, classes, options);
  try {
    SingleThreaded one_thread;
    auto data =
        cv::ml::TrainData::create(model.scaler_.transform(inputs), cv::ml::ROW_SAMPLE, targets);
    model.network_->train(data, cv::ml::ANN_MLP::NO_INPUT_SCALE | cv::ml::ANN_MLP::NO_OUTPUT_SCALE);
  } catch (const cv::Exception& e) {
    return Error{ErrorCode::InvalidArgument, model.feature_ + ": training failed: " + e.err};
  }
  if (!model.network_->isTrained()) {
    return Error{ErrorCode::InvalidArgument, model.feature_ + ": training did not converge"};
  }
  return model;
}

Result<std::vector<double>> MlpClassifier::classify(std::span<const float> inputs) const {
  if (static_cast<int>(inputs.size()) != inputCount()) {
    return Error{ErrorCode::InvalidInput, feature_ + ": expected " + std::to_string(inputCount()) +
                                              " inputs, got " + std::to_string(inputs.size())};
  }
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    if (!std::isfinite(inputs[i])) {
      return Error{ErrorCode::InvalidInput,
                   feature_ + ": input " + std::to_string(i) + " is not a finite number"};
    }
  }
  cv::Mat row(1, inputCount(), CV_32F);
  for (int c = 0; c < inputCount(); ++c) row.at<float>(c) = inputs[static_cast<std::size_t>(c)];
  cv::Mat outputs;
  network_->predict(scaler_.transform(row), outputs);
  const std::size_t outputs_count = networkClassCount();
  std::vector<double> percentages(labels_.size(), 0.0);
  double sum = 0;
  for (std::size_t k = 0; k < outputs_count; ++k) {
    percentages[k] =
        std::max(0.0, static_cast<double>(outputs.at<float>(0, static_cast<int>(k))) + target_);
    sum += percentages[k];
  }
  for (std::size_t k = 0; k < outputs_count; ++k) {
    percentages[k] = sum > 0 ? percentages[k] / sum : 1.0 / static_cast<double>(outputs_count);
  }
  return percentages;
}

Result<int> MlpClassifier::addExampleClass(const std::string& label) {
  if (!novelty_) {
    return Error{ErrorCode::InvalidInput, feature_ +
                                              ": the model has no novelty model to hold a new "
                                              "class; retrain it with hybridcat train"};
  }
  // The label becomes a characteristic of the learner's schema (core/schema.h).
  if (label.empty() || label == "unknown" ||
      label.find_first_of(",\" \t\r\n\v\f") != std::string::npos) {
    return Error{ErrorCode::InvalidInput, feature_ + ": '" + label +
                                              "' cannot name a class (empty, 'unknown', or with "
                                              "',', '\"' or white space)"};
  }
  if (std::find(labels_.begin(), labels_.end(), label) != labels_.end()) {
    return Error{ErrorCode::InvalidInput, feature_ + ": '" + label + "' is a class already"};
  }
  std::vector<double> known(
      novelty_->thresholds().begin(),
      novelty_->thresholds().begin() + static_cast<std::ptrdiff_t>(networkClassCount()));
  std::nth_element(known.begin(), known.begin() + static_cast<std::ptrdiff_t>(known.size() / 2),
                   known.end());
  auto added = novelty_->addClass(known[known.size() / 2]);
  if (!added) return added.error();
  labels_.push_back(label);
  ++example_classes_;
  return *added;
}

std::string MlpClassifier::toYaml() const {
  cv::FileStorage storage(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  storage << "format" << kFormat << "version" << kVersion << "feature" << feature_;
  storage << "labels"
          << "[";
  for (std::size_t k = 0; k < networkClassCount(); ++k) storage << labels_[k];
  storage << "]";
  // Only a model with named classes has the node, so every other file stays as it was.
  if (example_classes_ > 0) {
    storage << "example_labels"
            << "[";
    for (std::size_t k = networkClassCount(); k < labels_.size(); ++k) storage << labels_[k];
    storage << "]";
  }
  storage << "target" << target_;
  if (!provenance_.empty()) storage << "provenance" << provenance_;
  scaler_.write(storage, "scaler");
  storage << "network"
          << "{";
  network_->write(storage);
  storage << "}";
  if (novelty_) novelty_->write(storage, "novelty");
  return storage.releaseAndGetString();
}

Status MlpClassifier::save(const std::string& path) const {
  // Written next to the target and renamed, so a crash never leaves half a model in place.
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << toYaml();
    if (!out.flush()) return Error{ErrorCode::IoError, temporary + ": cannot write the model"};
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) return Error{ErrorCode::IoError, path + ": cannot replace the model: " + ec.message()};
  return Ok{};
}

Result<MlpClassifier> MlpClassifier::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{ErrorCode::IoError, path + ": cannot open the model file"};
  std::stringstream text;
  text << in.rdbuf();
  return fromYaml(text.str(), path);
}

Result<MlpClassifier> MlpClassifier::fromYaml(const std::string& yaml, std::string_view name) {
  std::string where(name);
  where += ": ";
  if (yaml.empty()) return Error{ErrorCode::ParseError, where + "the model file is empty"};
  try {
    cv::FileStorage storage(yaml, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    if (!storage.isOpened()) {
      return Error{ErrorCode::ParseError, where + "not a readable OpenCV FileStorage file"};
    }
    auto model = read(storage, name);
    return model;
  } catch (const cv::Exception& e) {
    return Error{ErrorCode::ParseError, where + "damaged model file (" + e.err + ")"};
  }
}

Result<MlpClassifier> MlpClassifier::read(cv::FileStorage& storage, std::string_view name) {
  std::string where(name);
  where += ": ";
  std::string format;
  storage["format"] >> format;
  if (format != kFormat) {
    return Error{ErrorCode::Unsupported, where + "not a hybridcat MLP model (format is not '" +
                                             std::string(kFormat) + "')"};
  }
  int version = 0;
  storage["version"] >> version;
  if (version != kVersion) {
    return Error{ErrorCode::Unsupported, where + "model version " + std::to_string(version) +
                                             " is not supported (this build reads version " +
                                             std::to_string(kVersion) + ")"};
  }
  MlpClassifier model;
  storage["feature"] >> model.feature_;
  const cv::FileNode labels = storage["labels"];
  if (!labels.isSeq() || labels.size() < 2) {
    return Error{ErrorCode::ParseError, where + "the label map needs at least two classes"};
  }
  for (const auto& label : labels) model.labels_.push_back(static_cast<std::string>(label));
  const std::size_t network_labels = model.labels_.size();
  storage["target"] >> model.target_;
  if (!(model.target_ > 0 && model.target_ < 1)) {
    return Error{ErrorCode::ParseError, where + "the output target must be in (0, 1)"};
  }
  // Optional: models written before it existed have none.
  if (const cv::FileNode provenance = storage["provenance"]; provenance.isString()) {
    model.provenance_ = static_cast<std::string>(provenance);
  }
  auto scaler = StandardScaler::read(storage["scaler"]);
  if (!scaler) return Error{ErrorCode::ParseError, where + scaler.error().message};
  model.scaler_ = std::move(*scaler);
  const cv::FileNode network = storage["network"];
  if (network.empty() || !network.isMap()) {
    return Error{ErrorCode::ParseError, where + "the network node is missing"};
  }
  model.network_ = cv::ml::ANN_MLP::create();
  model.network_->read(network);
  // A missing or empty network node still yields an object; only these checks tell.
  if (!model.network_->isTrained()) {
    return Error{ErrorCode::ParseError, where + "the network is missing or untrained"};
  }
  const cv::Mat sizes = model.network_->getLayerSizes();
  if (sizes.total() != 3) {
    return Error{ErrorCode::ParseError, where + "the network must have exactly one hidden layer"};
  }
  const int inputs = sizes.at<int>(0);
  model.hidden_nodes_ = sizes.at<int>(1);
  const int outputs = sizes.at<int>(2);
  if (inputs != model.scaler_.inputCount() || outputs != static_cast<int>(network_labels)) {
    return Error{ErrorCode::ParseError,
                 where + "layer sizes " + std::to_string(inputs) + "-" +
                     std::to_string(model.hidden_nodes_) + "-" + std::to_string(outputs) +
                     " do not match " + std::to_string(model.scaler_.inputCount()) +
                     " scaled inputs and " + std::to_string(network_labels) + " labels"};
  }
  if (const cv::FileNode named = storage["example_labels"]; !named.empty()) {
    if (!named.isSeq()) return Error{ErrorCode::ParseError, where + "example_labels is no list"};
    for (const auto& label : named) {
      const std::string named_label = static_cast<std::string>(label);
      if (named_label.empty() || std::find(model.labels_.begin(), model.labels_.end(),
                                           named_label) != model.labels_.end()) {
        return Error{ErrorCode::ParseError,
                     where + "example label '" + named_label + "' is empty or a class already"};
      }
      model.labels_.push_back(named_label);
      ++model.example_classes_;
    }
  }
  // Optional: models written before it existed have none.
  if (const cv::FileNode novelty = storage["novelty"]; !novelty.empty()) {
    auto read_novelty = NoveltyModel::read(novelty);
    if (!read_novelty) return Error{ErrorCode::ParseError, where + read_novelty.error().message};
    if (read_novelty->thresholds().size() != model.labels_.size()) {
      return Error{ErrorCode::ParseError,
                   where + "the novelty model's classes are not the model's labels"};
    }
    model.novelty_ = std::move(*read_novelty);
  }
  if (model.example_classes_ > 0 && !model.novelty_) {
    return Error{ErrorCode::ParseError,
                 where + "example labels need the novelty model that holds their examples"};
  }
  return model;
}

}  // namespace hybridcat::learning
