// Embedding the learner: a supervisor teaches it where apples and blocks go, one object at a
// time, and the program prints each decision with its reason, then the knowledge it formed.

#include <hybridcat/hybridcat.h>

#include <cstdio>
#include <vector>

using namespace hybridcat::knowledge;

int main() {
  auto created =
      Learner::create(hybridcat::Schema::sortingScenario(), hybridcat::ActionSet::sortingScenario(),
                      LearnerOptions::defaults(), /*seed=*/42);
  if (!created) {
    std::fprintf(stderr, "%s\n", created.error().message.c_str());
    return 1;
  }
  Learner& learner = *created;

  struct Shown {
    const char* name;
    std::vector<double> features;  // color red, green, yellow, brown; shape circular, rect.
    const char* correct;
  };
  const std::vector<Shown> objects = {
      {"red apple", {1, 0, 0, 0, 1, 0}, "fruit-basket"},
      {"red block", {1, 0, 0, 0, 0, 1}, "toy-box"},
      {"green block", {0, 1, 0, 0, 0, 1}, "toy-box"},
      {"yellow block", {0, 0, 1, 0, 0, 1}, "toy-box"},
      {"green apple", {0, 1, 0, 0, 1, 0}, "fruit-basket"},
      {"brown apple", {0, 0, 0, 1, 1, 0}, "rubbish-bin"},
      {"red apple", {0.9, 0, 0, 0.1, 0.95, 0.05}, "fruit-basket"},
  };
  for (const Shown& object : objects) {
    auto decision = learner.perceive(object.features);
    if (!decision) {
      std::fprintf(stderr, "%s\n", decision.error().message.c_str());
      return 1;
    }
    const std::string& action = learner.actions().name(decision->action);
    const Reward reward = action == object.correct ? Reward::Positive : Reward::Negative;
    std::printf("%-12s -> %-12s (%s", object.name, action.c_str(),
                std::string(toString(decision->rule)).c_str());
    if (decision->rule == SelectionRule::Analogy) {
      std::printf(" with category %llu, similarity %.3f",
                  static_cast<unsigned long long>(decision->analogy), decision->analogy_similarity);
    }
    std::printf(") reward %s\n", std::string(toString(reward)).c_str());
    if (auto summary = learner.reward(*decision, reward); !summary) return 1;
  }

  std::printf("\n%zu categories; weights color %.3f shape %.3f experience %.3f\n",
              learner.categoryCount(), learner.weights()[0], learner.weights()[1],
              learner.weights()[2]);
  for (CategoryId id : learner.categoryIds()) {
    const Category& category = *learner.findCategory(id);
    std::printf("category %llu: %lld objects, %zu color vectors\n",
                static_cast<unsigned long long>(id), static_cast<long long>(category.objects),
                category.features[0].size());
  }
  return 0;
}
