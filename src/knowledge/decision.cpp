#include "hybridcat/knowledge/decision.h"

namespace hybridcat::knowledge {

std::string_view toString(SelectionRule rule) {
  switch (rule) {
    case SelectionRule::OwnExperience:
      return "own-experience";
    case SelectionRule::Analogy:
      return "analogy";
    case SelectionRule::Untried:
      return "untried";
    case SelectionRule::AllNegative:
      return "all-negative";
    case SelectionRule::Exploration:
      return "exploration";
  }
  return "?";
}

std::string_view toString(WeightCause cause) {
  switch (cause) {
    case WeightCause::Merge:
      return "merge";
    case WeightCause::Split:
      return "split";
    case WeightCause::Contradiction:
      return "contradiction";
    case WeightCause::Witness:
      return "witness";
  }
  return "?";
}

std::string_view toString(Event::Kind kind) {
  switch (kind) {
    case Event::Kind::Created:
      return "created";
    case Event::Kind::Assigned:
      return "assigned";
    case Event::Kind::Split:
      return "split";
    case Event::Kind::Merged:
      return "merged";
    case Event::Kind::Removed:
      return "removed";
    case Event::Kind::WeightsAdapted:
      return "weights-adapted";
    case Event::Kind::WorldChanged:
      return "world-changed";
    case Event::Kind::Relearned:
      return "relearned";
  }
  return "?";
}

}  // namespace hybridcat::knowledge
