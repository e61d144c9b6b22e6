#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "hybridcat/core/result.h"
#include "hybridcat/knowledge/decision.h"
#include "hybridcat/knowledge/learner_state.h"

namespace hybridcat::io {

/// The knowledge export format (docs/file_formats.md): a JSON object with "format":
/// "hybridcat-knowledge", "version": 1, the schema, actions, options, weights, step counters,
/// the random engine state and the categories. Numbers are written so that they read back as
/// the same doubles, so export followed by import is exact.
inline constexpr const char* kKnowledgeFormat = "hybridcat-knowledge";
inline constexpr int kKnowledgeVersion = 1;

nlohmann::json knowledgeToJson(const knowledge::LearnerState& state);

/// Reads a state; an unknown format, a newer version or a malformed field is an error naming
/// the field. The state is not yet checked against itself: Learner::fromState() does that.
Result<knowledge::LearnerState> knowledgeFromJson(const nlohmann::json& json);

/// A decision and structural events as JSON (the episode log; actions by name).
nlohmann::json decisionToJson(const knowledge::Decision& decision, const ActionSet& actions);
Result<knowledge::Decision> decisionFromJson(const nlohmann::json& json, const ActionSet& actions);
nlohmann::json eventsToJson(const std::vector<knowledge::Event>& events);
Result<std::vector<knowledge::Event>> eventsFromJson(const nlohmann::json& json);

/// Parses text, then knowledgeFromJson(); `source` names the input in messages.
Result<knowledge::LearnerState> parseKnowledge(const std::string& text, const std::string& source);

}  // namespace hybridcat::io
