// Uses the installed library: perceives a drawn red disc with the shipped models, then learns
// that red apples go into the fruit basket.
#include <hybridcat/hybridcat.h>

#include <array>
#include <cstdio>
#include <opencv2/imgproc.hpp>

int main() {
  using namespace hybridcat::knowledge;
  auto perception = hybridcat::vision::Perception::withShippedModels();
  if (!perception) return 1;
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(200, 205, 210));
  cv::circle(image, {160, 120}, 60, cv::Scalar(40, 40, 210), cv::FILLED);
  auto percept = perception->perceive(image, "drawn disc");
  if (!percept) return 1;
  const std::vector<double> seen = percept->featureValues();

  auto learner = Learner::create(perception->schema(), hybridcat::ActionSet::sortingScenario(),
                                 LearnerOptions::defaults(), 1);
  if (!learner) return 1;
  const hybridcat::ActionId fruit_basket = learner->actions().find("fruit-basket").value();
  for (int i = 0; i < 10; ++i) {
    auto decision = learner->perceive(seen);
    if (!decision) return 1;
    const Reward reward = decision->action == fruit_basket ? Reward::Positive : Reward::Negative;
    if (!learner->reward(*decision, reward)) return 1;
  }
  auto last = learner->perceive(seen);
  if (!last || last->action != fruit_basket) return 1;
  std::printf("hybridcat %s consumer: drawn disc (red %.0f%%, circular %.0f%%) -> %s\n",
              hybridcat::kVersion, 100 * seen[0], 100 * seen[4],
              learner->actions().name(last->action).c_str());
  return 0;
}
