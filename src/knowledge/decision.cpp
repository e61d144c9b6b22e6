#include "hybridcat/knowledge/decision.h"

namespace hybridcat::knowledge {
namespace {

constexpr EnumNames<SelectionRule, 6> kSelectionRuleNames{
    "selection rule",
    {{{SelectionRule::OwnExperience, "own-experience"},
      {SelectionRule::Analogy, "analogy"},
      {SelectionRule::Untried, "untried"},
      {SelectionRule::AllNegative, "all-negative"},
      {SelectionRule::RetryFailed, "retry-failed"},
      {SelectionRule::Exploration, "exploration"}}}};

constexpr EnumNames<WeightCause, 4> kWeightCauseNames{
    "weight cause",
    {{{WeightCause::Merge, "merge"},
      {WeightCause::Split, "split"},
      {WeightCause::Contradiction, "contradiction"},
      {WeightCause::Witness, "witness"}}}};

constexpr EnumNames<Event::Kind, 10> kEventKindNames{
    "event",
    {{{Event::Kind::Created, "created"},
      {Event::Kind::Assigned, "assigned"},
      {Event::Kind::Split, "split"},
      {Event::Kind::Merged, "merged"},
      {Event::Kind::Removed, "removed"},
      {Event::Kind::WeightsAdapted, "weights-adapted"},
      {Event::Kind::WorldChanged, "world-changed"},
      {Event::Kind::Relearned, "relearned"},
      {Event::Kind::Doubted, "doubted"},
      {Event::Kind::Faded, "faded"}}}};

}  // namespace

const EnumNames<SelectionRule, 6>& enumNames(SelectionRule) { return kSelectionRuleNames; }
const EnumNames<WeightCause, 4>& enumNames(WeightCause) { return kWeightCauseNames; }
const EnumNames<Event::Kind, 10>& enumNames(Event::Kind) { return kEventKindNames; }

std::string_view toString(SelectionRule rule) { return kSelectionRuleNames.name(rule); }
std::string_view toString(WeightCause cause) { return kWeightCauseNames.name(cause); }
std::string_view toString(Event::Kind kind) { return kEventKindNames.name(kind); }

}  // namespace hybridcat::knowledge
