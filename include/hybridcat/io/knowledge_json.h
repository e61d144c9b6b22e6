#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "hybridcat/core/result.h"
#include "hybridcat/io/knowledge_store.h"
#include "hybridcat/knowledge/decision.h"
#include "hybridcat/knowledge/learner.h"
#include "hybridcat/knowledge/learner_state.h"

namespace hybridcat::io {

/// The knowledge export format (docs/file_formats.md): a JSON object with "format":
/// "hybridcat-knowledge", "version": 1, the schema, actions, options, weights, step counters,
/// the random engine state and the categories. Numbers are written so that they read back as
/// the same doubles, so export followed by import is exact. Version 2 writes numeric options
/// as numbers (version 1 wrote every option as a string; both read).
inline constexpr const char* kKnowledgeFormat = "hybridcat-knowledge";
inline constexpr int kKnowledgeVersion = 2;

/// The learner's options by name (knowledge::learnerParameters()): numbers as numbers, named
/// readings as strings. The one encoding of options, in knowledge files and every result.
nlohmann::json optionsToJson(const knowledge::LearnerOptions& options);
/// Reads options written by optionsToJson(), or strings of numbers; an option not named keeps
/// its value in `base`. An unknown name or a bad value is a ParseError naming it.
Result<knowledge::LearnerOptions> optionsFromJson(const nlohmann::json& json,
                                                  knowledge::LearnerOptions base);

nlohmann::json knowledgeToJson(const knowledge::LearnerState& state);

/// A category's joints (fit_test = joint-first): [{"count": 3, "vectors": [0, 1]}, ...], the
/// vectors numbered per feature from 0. The knowledge file and the store write them alike.
nlohmann::json jointsToJson(const std::vector<knowledge::JointVector>& joints);
/// Reads jointsToJson()'s encoding; a malformed entry is a ParseError naming it. Whether the
/// joints fit their category is Learner::fromState()'s check.
Result<std::vector<knowledge::JointVector>> jointsFromJson(const nlohmann::json& json);

/// Reads a state; an unknown format, a newer version or a malformed field is an error naming
/// the field. The state is not yet checked against itself: Learner::fromState() does that.
Result<knowledge::LearnerState> knowledgeFromJson(const nlohmann::json& json);

/// A decision and structural events as JSON (the episode log; actions by name).
nlohmann::json decisionToJson(const knowledge::Decision& decision, const ActionSet& actions);
Result<knowledge::Decision> decisionFromJson(const nlohmann::json& json, const ActionSet& actions);
nlohmann::json eventsToJson(const std::vector<knowledge::Event>& events);
Result<std::vector<knowledge::Event>> eventsFromJson(const nlohmann::json& json);

/// Every learner option with its description, its range or choices, and its value in each
/// preset (knowledge::LearnerOptions::presetNames()), as `hybridcat params --json` prints.
nlohmann::json parametersToJson();

/// One logged episode as `hybridcat kb history --json` prints it.
nlohmann::json episodeToJson(const Episode& episode, const ActionSet& actions);

/// The name and version of the history document.
inline constexpr const char* kHistoryFormat = "hybridcat-history";
inline constexpr int kHistoryVersion = 1;

/// What `hybridcat kb history --json` prints: {"provenance": ..., "episodes": [...]}, every
/// episode as episodeToJson() writes it, oldest first.
nlohmann::json historyDocument(const std::vector<Episode>& episodes, const ActionSet& actions);

/// The learner's weights by attribute name: {"color": 1.0, "shape": 1.0, "experience": 1.0}.
nlohmann::json weightsToJson(std::span<const double> weights, const Schema& schema);

/// What `hybridcat kb show --json` prints: the knowledge (knowledgeToJson()) with the number of
/// logged episodes, the weights by name, the category ids and their similarity matrix
/// (normalised equation 1).
nlohmann::json knowledgeDocument(const knowledge::Learner& learner, std::int64_t episodes);

/// Parses text, then knowledgeFromJson(); `source` names the input in messages.
Result<knowledge::LearnerState> parseKnowledge(const std::string& text, const std::string& source);

}  // namespace hybridcat::io
