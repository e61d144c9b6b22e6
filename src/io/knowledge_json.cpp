#include "hybridcat/io/knowledge_json.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <type_traits>

#include "hybridcat/io/provenance_json.h"
#include "hybridcat/knowledge/weights.h"

namespace hybridcat::io {
namespace {

using nlohmann::json;
using namespace knowledge;

Error bad(const std::string& what) {
  return Error{ErrorCode::ParseError, "knowledge file: " + what};
}

// A field that must hold a whole number but holds another number, or one beyond its type.
struct NotAWholeNumber : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The whole number in `value`, as Int. nlohmann's get<Int>() converts any number, and a
// float beyond Int (a "version" of 2e31, read as a float) is undefined behaviour.
template <typename Int>
Int wholeNumber(const json& value, std::string_view name) {
  const auto refuse = [&] {
    return NotAWholeNumber(std::string(name) + ": " + value.dump() +
                           " is not a whole number from " +
                           std::to_string(std::numeric_limits<Int>::min()) + " to " +
                           std::to_string(std::numeric_limits<Int>::max()));
  };
  if (value.is_number_unsigned()) {
    const auto number = value.get<std::uint64_t>();
    if (number > static_cast<std::uint64_t>(std::numeric_limits<Int>::max())) throw refuse();
    return static_cast<Int>(number);
  }
  if (!value.is_number_integer()) {
    if (!value.is_number()) return value.get<Int>();  // nlohmann's type error names it
    throw refuse();
  }
  const auto number = value.get<std::int64_t>();
  if (number < 0 && !std::is_signed_v<Int>) throw refuse();
  if constexpr (std::is_signed_v<Int>) {
    if (number < static_cast<std::int64_t>(std::numeric_limits<Int>::min()) ||
        number > static_cast<std::int64_t>(std::numeric_limits<Int>::max())) {
      throw refuse();
    }
  } else {
    if (static_cast<std::uint64_t>(number) > std::numeric_limits<Int>::max()) throw refuse();
  }
  return static_cast<Int>(number);
}

// Per-action counts as {action: count}, the zero ones left out.
template <typename Count>
json actionCounts(const std::vector<Count>& counts, const ActionSet& actions) {
  json out = json::object();
  for (std::size_t a = 0; a < counts.size(); ++a) {
    if (counts[a] != 0) out[actions.name(a)] = counts[a];
  }
  return out;
}

// Reads actionCounts() back into `counts` (one per action, zero unless named); an error names
// the category and the field.
template <typename Count>
std::optional<Error> readActionCounts(const json& category,
                                      const char* field,
                                      CategoryId id,
                                      const ActionSet& actions,
                                      std::vector<Count>& counts) {
  counts.assign(actions.size(), 0);
  const auto found = category.find(field);
  if (found == category.end()) return std::nullopt;
  for (const auto& [action, value] : found->items()) {
    auto a = actions.lookup(action);
    if (!a) return bad("category " + std::to_string(id) + ": " + a.error().message);
    counts[*a] = wholeNumber<Count>(value, field);
  }
  return std::nullopt;
}

// The reward estimates (D53) of the actions that counted some: {"action": {"mean", "rewards"}}.
json estimatesToJson(const Category& c, const ActionSet& actions) {
  json out = json::object();
  for (std::size_t a = 0; a < c.rewarded.size(); ++a) {
    if (c.rewarded[a] == 0) continue;
    out[actions.name(a)] = {{"mean", c.estimates[a]}, {"rewards", c.rewarded[a]}};
  }
  return out;
}

std::optional<Error> readEstimates(const json& category, Category& c, const ActionSet& actions) {
  c.estimates.assign(actions.size(), 0.0);
  c.rewarded.assign(actions.size(), 0);
  const auto found = category.find("estimates");
  if (found == category.end()) return std::nullopt;
  for (const auto& [action, value] : found->items()) {
    auto a = actions.lookup(action);
    if (!a) return bad("category " + std::to_string(c.id) + ": " + a.error().message);
    if (!value.at("mean").is_number()) {
      return bad("category " + std::to_string(c.id) + ": the estimate of " + action + " is " +
                 value.at("mean").dump() + ", not a number");
    }
    c.estimates[*a] = value.at("mean").get<double>();
    c.rewarded[*a] = wholeNumber<std::uint32_t>(value.at("rewards"), "rewards");
  }
  return std::nullopt;
}

}  // namespace

json optionsToJson(const LearnerOptions& options) {
  json out = json::object();
  for (const ParameterInfo& p : learnerParameters()) {
    const std::string value = getParameter(options, p.name).value();
    if (p.numeric) {
      out[p.name] = std::stod(value);
    } else {
      out[p.name] = value;
    }
  }
  return out;
}

Result<LearnerOptions> optionsFromJson(const json& j, LearnerOptions base) {
  if (!j.is_object()) {
    return Error{ErrorCode::ParseError, "options: expected an object of option names"};
  }
  for (const auto& [name, value] : j.items()) {
    std::string text;
    if (value.is_string()) {
      text = value.get<std::string>();
    } else if (value.is_number()) {
      // Shortest text that reads back as the same double.
      text = value.dump();
    } else {
      return Error{ErrorCode::ParseError, "options: " + name + " must be a number or a name"};
    }
    auto status = setParameter(base, name, text);
    if (!status) return Error{ErrorCode::ParseError, "options: " + status.error().message};
  }
  return base;
}

json parametersToJson() {
  std::vector<json> presets;
  const auto names = LearnerOptions::presetNames();
  for (const auto& name : names)
    presets.push_back(optionsToJson(LearnerOptions::preset(name).value()));
  json out = json::array();
  for (const ParameterInfo& p : learnerParameters()) {
    json entry{{"name", p.name}, {"description", p.description}, {"group", p.group}};
    if (!p.acts_only_with.empty()) entry["acts_only_with"] = p.acts_only_with;
    if (p.numeric) {
      entry["min"] = p.min;
      entry["max"] = p.max;
    } else {
      entry["choices"] = p.choices;
    }
    for (std::size_t i = 0; i < names.size(); ++i) entry[names[i]] = presets[i].at(p.name);
    out.push_back(std::move(entry));
  }
  return out;
}

json historyDocument(const std::vector<Episode>& episodes, const ActionSet& actions) {
  json list = json::array();
  for (const Episode& e : episodes) list.push_back(episodeToJson(e, actions));
  return {{"provenance", provenanceToJson(makeProvenance(kHistoryFormat, kHistoryVersion))},
          {"episodes", std::move(list)}};
}

json weightsToJson(std::span<const double> weights, const Schema& schema) {
  json out = json::object();
  const auto names = weightNames(schema);
  for (std::size_t i = 0; i < weights.size() && i < names.size(); ++i) out[names[i]] = weights[i];
  return out;
}

json episodeToJson(const Episode& e, const ActionSet& actions) {
  json out = {{"id", e.id},
              {"time", e.time},
              {"source", e.source},
              {"features", e.features},
              {"decision", decisionToJson(e.decision, actions)},
              {"performed", actions.name(e.performed)},
              {"reward", formatRewardValue(e.reward)},
              {"events", eventsToJson(e.events)}};
  if (e.correct_action) out["correct_action"] = actions.name(*e.correct_action);
  if (!e.request_id.empty()) out["request_id"] = e.request_id;
  return out;
}

json knowledgeDocument(const Learner& learner, std::int64_t episodes) {
  json out = knowledgeToJson(learner.state());
  out["episodes"] = episodes;
  out["weights"] = weightsToJson(learner.weights(), learner.schema());
  const auto ids = learner.categoryIds();
  const auto matrix = learner.similarityMatrix();
  json similarities = json::array();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const auto row = matrix.begin() + static_cast<std::ptrdiff_t>(i * ids.size());
    similarities.push_back(std::vector<double>(row, row + static_cast<std::ptrdiff_t>(ids.size())));
  }
  out["category_ids"] = ids;
  out["similarities"] = similarities;
  return out;
}

json jointsToJson(const std::vector<JointVector>& joints) {
  json out = json::array();
  for (const JointVector& joint : joints) {
    json entry = {{"count", joint.count}, {"vectors", joint.vectors}};
    // In the actions' order; written only once some reward agreed (lapses = doubt).
    if (!joint.agreed.empty()) entry["agreed"] = joint.agreed;
    // Written only while a doubt of this kind waits (doubt_settled_by = same-kind).
    if (std::find(joint.doubted.begin(), joint.doubted.end(), 1) != joint.doubted.end()) {
      entry["doubted"] = joint.doubted;
    }
    // Written only while one is marked (failed_retry = record).
    if (std::find(joint.overturned.begin(), joint.overturned.end(), 1) != joint.overturned.end()) {
      entry["overturned"] = joint.overturned;
    }
    out.push_back(std::move(entry));
  }
  return out;
}

Result<std::vector<JointVector>> jointsFromJson(const json& j) {
  try {
    if (!j.is_array()) return Error{ErrorCode::ParseError, "joints: not a list"};
    std::vector<JointVector> joints;
    for (const json& entry : j) {
      JointVector joint;
      joint.count = wholeNumber<std::int64_t>(entry.at("count"), "joint count");
      for (const json& index : entry.at("vectors")) {
        joint.vectors.push_back(wholeNumber<std::uint32_t>(index, "joint vector"));
      }
      if (const auto agreed = entry.find("agreed"); agreed != entry.end()) {
        for (const json& count : *agreed) {
          joint.agreed.push_back(wholeNumber<std::uint32_t>(count, "joint agreement count"));
        }
      }
      if (const auto doubted = entry.find("doubted"); doubted != entry.end()) {
        for (const json& flag : *doubted) {
          joint.doubted.push_back(wholeNumber<std::uint8_t>(flag, "joint doubt"));
        }
      }
      if (const auto overturned = entry.find("overturned"); overturned != entry.end()) {
        for (const json& mark : *overturned) {
          joint.overturned.push_back(wholeNumber<std::uint8_t>(mark, "joint overturned mark"));
        }
      }
      joints.push_back(std::move(joint));
    }
    return joints;
  } catch (const json::exception& e) {
    return Error{ErrorCode::ParseError, std::string("joints: ") + e.what()};
  } catch (const NotAWholeNumber& e) {
    return Error{ErrorCode::ParseError, std::string("joints: ") + e.what()};
  }
}

json knowledgeToJson(const LearnerState& state) {
  json features = json::array();
  for (const Feature& f : state.schema.features()) {
    features.push_back({{"name", f.name}, {"characteristics", f.characteristics}});
  }
  json categories = json::array();
  for (const Category& c : state.categories) {
    json cf = json::array();
    for (const auto& vectors : c.features) {
      json vs = json::array();
      for (const IntervalVector& v : vectors) {
        json bounds = json::array();
        for (const Interval& i : v.bounds) bounds.push_back({i.lower, i.upper});
        vs.push_back({{"count", v.count}, {"intervals", bounds}});
      }
      cf.push_back(vs);
    }
    json experiences = json::object();
    for (std::size_t a = 0; a < c.experiences.size(); ++a) {
      if (c.experiences[a] != Experience::None) {
        experiences[state.actions.name(a)] = std::string(toString(c.experiences[a]));
      }
    }
    json category = {
        {"id", c.id}, {"objects", c.objects}, {"features", cf}, {"experiences", experiences}};
    // Written only when some count is set, so knowledge without them reads as before.
    if (json counts = actionCounts(c.contradictions, state.actions); !counts.empty()) {
      category["contradictions"] = std::move(counts);
    }
    if (json counts = actionCounts(c.confirmations, state.actions); !counts.empty()) {
      category["confirmations"] = std::move(counts);
    }
    if (json marks = actionCounts(c.doubted, state.actions); !marks.empty()) {
      category["doubted"] = std::move(marks);
    }
    if (!c.joints.empty()) category["joints"] = jointsToJson(c.joints);
    if (json estimates = estimatesToJson(c, state.actions); !estimates.empty()) {
      category["estimates"] = std::move(estimates);
    }
    if (c.last_seen != 0) {
      category["first_seen"] = c.first_seen;
      category["last_seen"] = c.last_seen;
    }
    categories.push_back(std::move(category));
  }
  json out = {{"format", kKnowledgeFormat},
              {"version", kKnowledgeVersion},
              {"features", features},
              {"actions", state.actions.names()},
              {"options", optionsToJson(state.options)},
              {"weights", state.weights},
              {"step", state.step},
              {"next_id", state.next_id},
              {"rng", state.rng},
              {"categories", categories}};
  // Written only when there is some, so knowledge without them reads as before.
  if (!state.hypothesis_scores.empty()) out["hypothesis_scores"] = state.hypothesis_scores;
  if (state.change_evidence != 0.0) out["change_evidence"] = state.change_evidence;
  if (state.world_changes != 0) out["world_changes"] = state.world_changes;
  if (state.volatility_evidence != 0.0) out["volatility_evidence"] = state.volatility_evidence;
  if (state.rewards_heard != 0) out["rewards_heard"] = state.rewards_heard;
  if (state.lapses_seen != 0) out["lapses_seen"] = state.lapses_seen;
  if (state.last_surprised != kNoCategory) out["last_surprised"] = state.last_surprised;
  return out;
}

Result<LearnerState> knowledgeFromJson(const json& j) {
  try {
    if (!j.is_object() || j.value("format", "") != kKnowledgeFormat) {
      return Error{ErrorCode::Unsupported, "not a hybridcat knowledge file (format is not '" +
                                               std::string(kKnowledgeFormat) + "')"};
    }
    const int version = wholeNumber<int>(j.at("version"), "version");
    if (version > kKnowledgeVersion) {
      return Error{ErrorCode::Unsupported, "knowledge file version " + std::to_string(version) +
                                               " is newer than this hybridcat reads (" +
                                               std::to_string(kKnowledgeVersion) +
                                               "); upgrade hybridcat"};
    }
    if (version < 1) return bad("version " + std::to_string(version) + " is not valid");
    std::vector<Feature> features;
    for (const json& f : j.at("features")) {
      features.push_back({f.at("name").get<std::string>(),
                          f.at("characteristics").get<std::vector<std::string>>()});
    }
    auto schema = Schema::create(features);
    if (!schema) return bad(schema.error().message);
    auto actions = ActionSet::create(j.at("actions").get<std::vector<std::string>>());
    if (!actions) return bad(actions.error().message);
    // Options a file does not name take their reference values: files written before an
    // option existed were learnt with the paper's reading.
    auto options = optionsFromJson(j.at("options"), LearnerOptions::reference());
    if (!options) return bad(options.error().message);
    LearnerState state{*schema, *actions, *options, {}, 0, 1, {}, {}, {}, 0.0};
    state.weights = j.at("weights").get<std::vector<double>>();
    // nlohmann converts -5 to 2^64 - 5 for an unsigned target; a count is refused instead.
    for (const char* count : {"step", "next_id"}) {
      if (!j.at(count).is_number_unsigned()) {
        return bad(std::string(count) + " is " + j.at(count).dump() + ", not a whole number >= 0");
      }
    }
    state.step = wholeNumber<std::uint64_t>(j.at("step"), "step");
    state.next_id = wholeNumber<CategoryId>(j.at("next_id"), "next_id");
    state.rng = j.at("rng").get<std::string>();
    if (const auto found = j.find("hypothesis_scores"); found != j.end()) {
      state.hypothesis_scores = found->get<std::vector<double>>();
    }
    for (const char* evidence : {"change_evidence", "volatility_evidence"}) {
      if (const auto found = j.find(evidence); found != j.end() && !found->is_number()) {
        return bad(std::string(evidence) + " is " + found->dump() + ", not a number");
      }
    }
    state.change_evidence = j.value("change_evidence", 0.0);
    state.volatility_evidence = j.value("volatility_evidence", 0.0);
    for (auto [name, field] : {std::pair{"world_changes", &LearnerState::world_changes},
                               std::pair{"rewards_heard", &LearnerState::rewards_heard},
                               std::pair{"lapses_seen", &LearnerState::lapses_seen},
                               std::pair{"last_surprised", &LearnerState::last_surprised}}) {
      const auto found = j.find(name);
      if (found == j.end()) continue;
      if (!found->is_number_unsigned()) {
        return bad(std::string(name) + " is " + found->dump() + ", not a whole number >= 0");
      }
      state.*field = wholeNumber<std::uint64_t>(*found, name);
    }
    for (const json& jc : j.at("categories")) {
      Category c;
      c.id = wholeNumber<CategoryId>(jc.at("id"), "id");
      c.objects = wholeNumber<std::int64_t>(jc.at("objects"), "objects");
      for (const json& jf : jc.at("features")) {
        std::vector<IntervalVector> vectors;
        for (const json& jv : jf) {
          IntervalVector v;
          v.count = wholeNumber<std::int64_t>(jv.at("count"), "count");
          for (const json& ji : jv.at("intervals")) {
            v.bounds.push_back({ji.at(0).get<double>(), ji.at(1).get<double>()});
          }
          vectors.push_back(std::move(v));
        }
        c.features.push_back(std::move(vectors));
      }
      c.experiences.assign(state.actions.size(), Experience::None);
      for (const auto& [action, value] : jc.at("experiences").items()) {
        auto a = state.actions.lookup(action);
        if (!a) return bad("category " + std::to_string(c.id) + ": " + a.error().message);
        auto e = parseExperience(value.get<std::string>());
        if (!e) return bad("category " + std::to_string(c.id) + ": " + e.error().message);
        c.experiences[*a] = *e;
      }
      for (auto error :
           {readActionCounts(jc, "contradictions", c.id, state.actions, c.contradictions),
            readActionCounts(jc, "confirmations", c.id, state.actions, c.confirmations),
            readActionCounts(jc, "doubted", c.id, state.actions, c.doubted)}) {
        if (error) return *error;
      }
      if (auto error = readEstimates(jc, c, state.actions)) return *error;
      if (const auto found = jc.find("joints"); found != jc.end()) {
        auto joints = jointsFromJson(*found);
        if (!joints) return bad("category " + std::to_string(c.id) + ": " + joints.error().message);
        c.joints = std::move(*joints);
      }
      c.first_seen = wholeNumber<std::uint64_t>(jc.value("first_seen", json(0)), "first_seen");
      c.last_seen = wholeNumber<std::uint64_t>(jc.value("last_seen", json(0)), "last_seen");
      state.categories.push_back(std::move(c));
    }
    return state;
  } catch (const json::exception& e) {
    return bad(e.what());
  } catch (const NotAWholeNumber& e) {
    return bad(e.what());
  }
}

json decisionToJson(const Decision& d, const ActionSet& actions) {
  return {{"step", d.step},
          {"category", d.category},
          {"new_category", d.new_category},
          {"action", actions.name(d.action)},
          {"rule", std::string(toString(d.rule))},
          {"analogy", d.analogy},
          {"analogy_similarity", d.analogy_similarity},
          {"most_similar", d.most_similar},
          {"most_similar_similarity", d.most_similar_similarity}};
}

Result<Decision> decisionFromJson(const json& j, const ActionSet& actions) {
  try {
    Decision d;
    d.step = wholeNumber<std::uint64_t>(j.at("step"), "step");
    d.category = wholeNumber<CategoryId>(j.at("category"), "category");
    d.new_category = j.at("new_category").get<bool>();
    auto action = actions.lookup(j.at("action").get<std::string>());
    if (!action) return bad(action.error().message);
    d.action = *action;
    auto rule = fromString<SelectionRule>(j.at("rule").get<std::string>());
    if (!rule) return bad(rule.error().message);
    d.rule = *rule;
    d.analogy = wholeNumber<CategoryId>(j.at("analogy"), "analogy");
    d.analogy_similarity = j.at("analogy_similarity").get<double>();
    d.most_similar = wholeNumber<CategoryId>(j.at("most_similar"), "most_similar");
    d.most_similar_similarity = j.at("most_similar_similarity").get<double>();
    return d;
  } catch (const json::exception& e) {
    return bad(std::string("decision: ") + e.what());
  } catch (const NotAWholeNumber& e) {
    return bad(std::string("decision: ") + e.what());
  }
}

json eventsToJson(const std::vector<Event>& events) {
  json out = json::array();
  for (const Event& e : events) {
    json j{{"kind", std::string(toString(e.kind))}, {"category", e.category}};
    if (e.other != kNoCategory) j["other"] = e.other;
    if (e.kind == Event::Kind::WeightsAdapted) {
      j["cause"] = std::string(toString(e.cause));
      j["attribute"] = e.attribute;
      j["amount"] = e.amount;
    }
    if (e.kind == Event::Kind::Faded) j["objects"] = static_cast<std::int64_t>(e.amount);
    out.push_back(j);
  }
  return out;
}

Result<std::vector<Event>> eventsFromJson(const json& j) {
  try {
    std::vector<Event> events;
    for (const json& je : j) {
      Event e;
      const std::string kind = je.at("kind").get<std::string>();
      bool known = false;
      for (auto k :
           {Event::Kind::Created, Event::Kind::Assigned, Event::Kind::Split, Event::Kind::Merged,
            Event::Kind::Removed, Event::Kind::WeightsAdapted, Event::Kind::WorldChanged,
            Event::Kind::Relearned, Event::Kind::Doubted, Event::Kind::Faded}) {
        if (toString(k) == kind) {
          e.kind = k;
          known = true;
        }
      }
      if (!known) return bad("unknown event '" + kind + "'");
      e.category = wholeNumber<CategoryId>(je.at("category"), "category");
      e.other = je.value("other", kNoCategory);
      if (e.kind == Event::Kind::WeightsAdapted) {
        const std::string cause = je.at("cause").get<std::string>();
        for (auto c : {WeightCause::Merge, WeightCause::Split, WeightCause::Contradiction,
                       WeightCause::Witness}) {
          if (toString(c) == cause) e.cause = c;
        }
        e.attribute = wholeNumber<std::size_t>(je.at("attribute"), "attribute");
        e.amount = je.at("amount").get<double>();
      }
      if (e.kind == Event::Kind::Faded) {
        e.amount = static_cast<double>(wholeNumber<std::int64_t>(je.at("objects"), "objects"));
      }
      events.push_back(e);
    }
    return events;
  } catch (const json::exception& e) {
    return bad(std::string("events: ") + e.what());
  } catch (const NotAWholeNumber& e) {
    return bad(std::string("events: ") + e.what());
  }
}

Result<LearnerState> parseKnowledge(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number like 1e999
    return Error{ErrorCode::ParseError, source + ": not valid JSON (" + e.what() + ")"};
  }
  auto state = knowledgeFromJson(j);
  if (!state) return Error{state.error().code, source + ": " + state.error().message};
  return state;
}

}  // namespace hybridcat::io
