// The knowledge JSON import (kb import, Learner.from_state): any text is refused or gives a
// state that the learner either refuses or restores and can step on.

#include "fuzz_input.h"
#include "hybridcat/io/knowledge_json.h"
#include "hybridcat/knowledge/learner.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hybridcat;
  auto state = io::parseKnowledge(std::string(fuzz::asText(data, size)), "fuzz.json");
  if (!state) return 0;
  auto learner = knowledge::Learner::fromState(*state);
  if (!learner) return 0;
  // A restored learner takes an object and a reward like any other.
  std::vector<double> object(learner->schema().valueCount(), 0.0);
  for (std::size_t f = 0; f < learner->schema().featureCount(); ++f) {
    object[learner->schema().offset(f)] = 1.0;
  }
  auto decision = learner->perceive(object);
  if (decision) (void)learner->reward(*decision, knowledge::Reward::Negative);
  return 0;
}
