// Image decoding and perception (classify, session, serve): any bytes are refused as an image,
// found to hold no object, or perceived into percentages that sum to 1 per feature.

#include <cmath>
#include <cstdlib>

#include "fuzz_input.h"
#include "hybridcat/vision/image_input.h"
#include "hybridcat/vision/perception.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hybridcat;
  static const vision::Perception perception = [] {
    vision::PerceptionOptions options;
    options.segmentation.mode = vision::SegmentationMode::Fast;
    return vision::Perception::withShippedModels(options).value();
  }();
  // Through the file reader that classify and session use: any format OpenCV decodes, any
  // depth and channel count, then the library's checks.
  const fuzz::InputFile file(data, size, "image");
  auto image = vision::loadColorImage(file.path());
  if (!image) return 0;
  auto percept = perception.perceive(*image, "fuzz image");
  if (!percept) return 0;
  for (const auto& shares : percept->percentages) {
    double sum = 0.0;
    for (double share : shares) sum += share;
    if (std::abs(sum - 1.0) > 1e-6) std::abort();
  }
  return 0;
}
