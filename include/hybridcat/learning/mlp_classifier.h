#pragma once

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hybridcat/core/result.h"
#include "hybridcat/learning/novelty_model.h"
#include "hybridcat/learning/scaler.h"

namespace hybridcat::learning {

/// How an MLP is trained (paper: "Feature extraction": one hidden layer, RPROP).
struct MlpOptions {
  /// Nodes of the one hidden layer: 10 for color and 2 for shape in the paper; >= 1.
  int hidden_nodes = 10;
  /// RPROP stops after this many epochs or when the error changes by less than `epsilon`.
  int max_iterations = 3000;
  double epsilon = 1e-7;
  /// Targets: `target` for the true class, -`target` for the others. Inside the open range
  /// (-1, 1) of the symmetric sigmoid with alpha = beta = 1, as OpenCV requires.
  double target = 0.9;

  std::optional<Error> validate() const;
};

/// One feature's classifier: scaler, OpenCV ANN_MLP (symmetric sigmoid, RPROP) and the label
/// map from output node to class name, saved together in one cv::FileStorage file.
///
/// classify() turns the network's outputs y (each near -target or +target) into percentages:
/// p_k = max(0, y_k + target), normalised to sum to 1 (uniform when every p_k is 0). So a
/// confident answer is close to one-hot and an output at the "no" level contributes nothing.
class MlpClassifier {
 public:
  /// Trains on `inputs` (N x D, CV_32F, finite) with `labels[i]` the class index of row i in
  /// `label_names`. Single-threaded, so the same data and options give the same network bit
  /// for bit; the initial weights come from OpenCV's fixed internal seed.
  static Result<MlpClassifier> train(std::string feature,
                                     std::vector<std::string> label_names,
                                     const cv::Mat& inputs,
                                     const std::vector<int>& labels,
                                     const MlpOptions& options);

  /// Class percentages (in labels() order, each in [0, 1], summing to 1) for one input
  /// vector. Wrong length or non-finite inputs are an InvalidInput error.
  Result<std::vector<double>> classify(std::span<const float> inputs) const;

  const std::string& feature() const { return feature_; }
  /// The network's classes, then those only site examples answer (addExampleClass()).
  const std::vector<std::string>& labels() const { return labels_; }
  /// How many of labels() are the network's outputs; the rest come from examples.
  std::size_t networkClassCount() const { return labels_.size() - example_classes_; }

  /// Adds a class the network has no output for, answered only where a site example of it is
  /// the nearest point of the novelty model (a color a person named that no render shows,
  /// docs/perception.md P15). classify() gives it 0; its novelty threshold is the median of
  /// the network classes' thresholds. Needs a novelty model; the name must be new and a
  /// valid characteristic (no ',', '"' or white space, not "unknown"). Returns its index.
  Result<int> addExampleClass(const std::string& label);
  int inputCount() const { return scaler_.inputCount(); }
  int hiddenNodes() const { return hidden_nodes_; }
  double target() const { return target_; }

  /// Where the model came from, in words (e.g. the training set's seed, size and palette);
  /// saved with it and empty when not set. Only for people: loading does not check it.
  const std::string& provenance() const { return provenance_; }
  void setProvenance(std::string provenance) { provenance_ = std::move(provenance); }

  /// What tells inputs unlike the training data (docs/perception.md, P12), saved with the
  /// model; nullptr for a model without one (written before it existed). Its inputs may be a
  /// richer extraction of the same object than the classifier's (for color: a, b and L).
  const NoveltyModel* novelty() const { return novelty_ ? &*novelty_ : nullptr; }
  void setNovelty(NoveltyModel novelty) { novelty_ = std::move(novelty); }

  /// The model as cv::FileStorage YAML text, and written to / read from a file.
  std::string toYaml() const;
  Status save(const std::string& path) const;
  static Result<MlpClassifier> load(const std::string& path);
  /// Reads YAML text; `name` says where it came from in error messages.
  static Result<MlpClassifier> fromYaml(const std::string& yaml, std::string_view name);

 private:
  static Result<MlpClassifier> read(cv::FileStorage& storage, std::string_view name);

  std::string feature_;
  std::vector<std::string> labels_;
  std::size_t example_classes_ = 0;  // the last labels_, which the network does not output
  StandardScaler scaler_;
  int hidden_nodes_ = 0;
  double target_ = 0.9;
  std::string provenance_;
  std::optional<NoveltyModel> novelty_;
  cv::Ptr<cv::ml::ANN_MLP> network_;
};

}  // namespace hybridcat::learning
