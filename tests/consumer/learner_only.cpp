// Uses only the installed hybridcat::knowledge target, as a robot that embeds the learner and
// brings its own perception would: no OpenCV header is needed to build this.
#include <hybridcat/knowledge/learner.h>

#include <cstdio>
#include <vector>

int main() {
  using namespace hybridcat::knowledge;
  auto learner =
      Learner::create(hybridcat::Schema::sortingScenario(), hybridcat::ActionSet::sortingScenario(),
                      LearnerOptions::defaults(), 1);
  if (!learner) return 1;
  const std::vector<double> red_apple = {1, 0, 0, 0, 1, 0};
  const hybridcat::ActionId basket = learner->actions().find("fruit-basket").value();
  for (int i = 0; i < 10; ++i) {
    auto decision = learner->perceive(red_apple);
    if (!decision) return 1;
    const Reward reward = decision->action == basket ? Reward::Positive : Reward::Negative;
    if (!learner->reward(*decision, reward)) return 1;
  }
  auto last = learner->perceive(red_apple);
  if (!last || last->action != basket) return 1;
  std::printf("hybridcat::knowledge alone: red apple -> %s\n",
              learner->actions().name(last->action).c_str());
  return 0;
}
