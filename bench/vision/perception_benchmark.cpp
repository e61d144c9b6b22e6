// Frames per second of perception on a 640x480 frame, from the decoded image to both
// percentage vectors, in each segmentation mode; the same without the color model's novelty
// model, which tells unknown colors (docs/perception.md, P12), for what that costs; and the cost
// of rendering one such frame. Then a table of eight objects (docs/perception.md, P14), from the
// decoded image to every object's percentages, in each mode.
// OpenCV's own worker threads are switched off so the numbers are for one core.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <opencv2/core.hpp>
#include <string>

#include "hybridcat/render/dataset.h"
#include "hybridcat/render/table_scene.h"
#include "hybridcat/vision/perception.h"

namespace {

using hybridcat::render::SceneOptions;

std::vector<cv::Mat> frames() {
  std::vector<cv::Mat> images;
  for (std::size_t i = 0; i < 16; ++i) {
    const auto spec =
        hybridcat::render::datasetScene(hybridcat::render::kHeldOutSeed, i, SceneOptions{});
    images.push_back(hybridcat::render::renderScene(spec).image);
  }
  return images;
}

// The shipped models, the color model without its novelty model when `novelty` is false.
hybridcat::Result<hybridcat::vision::Perception> shipped(
    const hybridcat::vision::PerceptionOptions& options, bool novelty) {
  using hybridcat::learning::MlpClassifier;
  if (novelty) return hybridcat::vision::Perception::withShippedModels(options);
  std::string color(hybridcat::vision::shippedColorModel());
  color.erase(color.find("\nnovelty:") + 1);
  auto color_model = MlpClassifier::fromYaml(color, "color model without novelty");
  if (!color_model) return color_model.error();
  auto shape_model = MlpClassifier::fromYaml(std::string(hybridcat::vision::shippedShapeModel()),
                                             "shipped shape model");
  if (!shape_model) return shape_model.error();
  return hybridcat::vision::Perception::paper(std::move(*color_model), std::move(*shape_model),
                                              options);
}

void perceive(benchmark::State& state,
              hybridcat::vision::SegmentationMode mode,
              bool novelty = true) {
  cv::setNumThreads(0);
  hybridcat::vision::PerceptionOptions options;
  options.segmentation.mode = mode;
  auto perception = shipped(options, novelty);
  if (!perception) {
    state.SkipWithError(perception.error().message.c_str());
    return;
  }
  const std::vector<cv::Mat> images = frames();
  std::size_t i = 0;
  for (auto _ : state) {
    auto percept = perception->perceive(images[i++ % images.size()]);
    benchmark::DoNotOptimize(percept);
  }
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_PerceiveAccurate(benchmark::State& state) {
  perceive(state, hybridcat::vision::SegmentationMode::Accurate);
}
void BM_PerceiveFast(benchmark::State& state) {
  perceive(state, hybridcat::vision::SegmentationMode::Fast);
}
void BM_PerceiveFastWithoutNovelty(benchmark::State& state) {
  perceive(state, hybridcat::vision::SegmentationMode::Fast, false);
}

// Tables of exactly eight objects, some touching or partly hidden, at 640x480.
std::vector<cv::Mat> tablesOfEight() {
  hybridcat::render::TableSceneOptions options;
  options.min_objects = 8;
  options.max_objects = 8;
  std::vector<cv::Mat> images;
  for (std::size_t i = 0; i < 8; ++i) {
    const auto spec =
        hybridcat::render::tableDatasetScene(hybridcat::render::kHeldOutSeed, i, options);
    images.push_back(hybridcat::render::renderTableScene(spec).image);
  }
  return images;
}

// `concavity_split` false: without the cut between notches (P14), for what it costs.
void perceiveEight(benchmark::State& state,
                   hybridcat::vision::SegmentationMode mode,
                   bool concavity_split = true) {
  cv::setNumThreads(0);
  hybridcat::vision::PerceptionOptions options;
  options.segmentation.mode = mode;
  if (!concavity_split) options.segmentation.concavity_split = 0.0;
  auto perception = hybridcat::vision::Perception::withShippedModels(options);
  if (!perception) {
    state.SkipWithError(perception.error().message.c_str());
    return;
  }
  const std::vector<cv::Mat> images = tablesOfEight();
  std::size_t i = 0;
  std::size_t found = 0;
  for (auto _ : state) {
    auto percepts = perception->perceiveAll(images[i++ % images.size()]);
    if (percepts) found += percepts->size();
    benchmark::DoNotOptimize(percepts);
  }
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["objects/frame"] =
      static_cast<double>(found) / static_cast<double>(std::max<std::size_t>(1, i));
}

void BM_PerceiveEightObjectsAccurate(benchmark::State& state) {
  perceiveEight(state, hybridcat::vision::SegmentationMode::Accurate);
}
void BM_PerceiveEightObjectsFast(benchmark::State& state) {
  perceiveEight(state, hybridcat::vision::SegmentationMode::Fast);
}

void BM_PerceiveEightObjectsAccurateWithoutConcavitySplit(benchmark::State& state) {
  perceiveEight(state, hybridcat::vision::SegmentationMode::Accurate, false);
}
void BM_PerceiveEightObjectsFastWithoutConcavitySplit(benchmark::State& state) {
  perceiveEight(state, hybridcat::vision::SegmentationMode::Fast, false);
}

void BM_Render640x480(benchmark::State& state) {
  cv::setNumThreads(0);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto spec = hybridcat::render::datasetScene(1, i++, SceneOptions{});
    benchmark::DoNotOptimize(hybridcat::render::renderScene(spec));
  }
}

BENCHMARK(BM_PerceiveAccurate)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PerceiveFast)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PerceiveFastWithoutNovelty)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PerceiveEightObjectsAccurate)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PerceiveEightObjectsFast)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PerceiveEightObjectsAccurateWithoutConcavitySplit)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PerceiveEightObjectsFastWithoutConcavitySplit)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Render640x480)->Unit(benchmark::kMillisecond);

}  // namespace
