// Uses the installed library: learns that red apples go into the fruit basket.
#include <hybridcat/hybridcat.h>

#include <array>
#include <cstdio>

int main() {
  using namespace hybridcat::knowledge;
  auto learner = Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(),
                                 LearnerOptions::defaults(), 1);
  if (!learner) return 1;
  const std::array<double, 6> red_apple{1, 0, 0, 0, 1, 0};
  const ActionId fruit_basket = learner->actions().find("fruit-basket").value();
  for (int i = 0; i < 10; ++i) {
    auto decision = learner->perceive(red_apple);
    if (!decision) return 1;
    const Reward reward = decision->action == fruit_basket ? Reward::Positive : Reward::Negative;
    if (!learner->reward(*decision, reward)) return 1;
  }
  auto last = learner->perceive(red_apple);
  if (!last || last->action != fruit_basket) return 1;
  std::printf("hybridcat %s consumer: red apple -> %s\n", hybridcat::kVersion,
              learner->actions().name(last->action).c_str());
  return 0;
}
