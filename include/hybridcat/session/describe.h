#pragma once

#include <span>
#include <string>
#include <vector>

#include "hybridcat/core/schema.h"
#include "hybridcat/knowledge/decision.h"
#include "hybridcat/knowledge/learner.h"

namespace hybridcat::session {

/// One line a person reads: "category 3 -> fruit-basket by analogy with category 1
/// (similarity 0.812)", or with the most similar category when no analogy was drawn.
std::string explainDecision(const knowledge::Decision& decision, const ActionSet& actions);

/// "color: red 0.98 green 0.01 ...; shape: circular 0.95 rectangular 0.05"
std::string describeFeatures(std::span<const double> values, const Schema& schema);

/// The structural events of a reward, each in a few words, as "; split off into 4 from 2,
/// weights adapted (...)"; empty when nothing structural happened.
std::string describeEvents(std::span<const knowledge::Event> events);

}  // namespace hybridcat::session
