#include "hybridcat/io/knowledge_json.h"

namespace hybridcat::io {
namespace {

using nlohmann::json;
using namespace knowledge;

Error bad(const std::string& what) {
  return Error{ErrorCode::ParseError, "knowledge file: " + what};
}

}  // namespace

json knowledgeToJson(const LearnerState& state) {
  json features = json::array();
  for (const Feature& f : state.schema.features()) {
    features.push_back({{"name", f.name}, {"characteristics", f.characteristics}});
  }
  json options = json::object();
  for (const ParameterInfo& p : learnerParameters()) {
    options[p.name] = getParameter(state.options, p.name).value();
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
    json contradictions = json::object();
    for (std::size_t a = 0; a < c.contradictions.size(); ++a) {
      if (c.contradictions[a] != 0) contradictions[state.actions.name(a)] = c.contradictions[a];
    }
    // Written only when some count is set, so knowledge without them reads as before.
    if (!contradictions.empty()) category["contradictions"] = contradictions;
    categories.push_back(std::move(category));
  }
  return {{"format", kKnowledgeFormat}, {"version", kKnowledgeVersion},
          {"features", features},       {"actions", state.actions.names()},
          {"options", options},         {"weights", state.weights},
          {"step", state.step},         {"next_id", state.next_id},
          {"rng", state.rng},           {"categories", categories}};
}

Result<LearnerState> knowledgeFromJson(const json& j) {
  try {
    if (!j.is_object() || j.value("format", "") != kKnowledgeFormat) {
      return Error{ErrorCode::Unsupported, "not a hybridcat knowledge file (format is not '" +
                                               std::string(kKnowledgeFormat) + "')"};
    }
    const int version = j.at("version").get<int>();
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
    LearnerOptions options = LearnerOptions::reference();
    for (const auto& [name, value] : j.at("options").items()) {
      auto status = setParameter(options, name, value.get<std::string>());
      if (!status) return bad("options: " + status.error().message);
    }
    LearnerState state{*schema, *actions, options, {}, 0, 1, {}, {}};
    state.weights = j.at("weights").get<std::vector<double>>();
    state.step = j.at("step").get<std::uint64_t>();
    state.next_id = j.at("next_id").get<CategoryId>();
    state.rng = j.at("rng").get<std::string>();
    for (const json& jc : j.at("categories")) {
      Category c;
      c.id = jc.at("id").get<CategoryId>();
      c.objects = jc.at("objects").get<std::int64_t>();
      for (const json& jf : jc.at("features")) {
        std::vector<IntervalVector> vectors;
        for (const json& jv : jf) {
          IntervalVector v;
          v.count = jv.at("count").get<std::int64_t>();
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
      c.contradictions.assign(state.actions.size(), 0);
      if (const auto found = jc.find("contradictions"); found != jc.end()) {
        for (const auto& [action, value] : found->items()) {
          auto a = state.actions.lookup(action);
          if (!a) return bad("category " + std::to_string(c.id) + ": " + a.error().message);
          c.contradictions[*a] = value.get<std::uint32_t>();
        }
      }
      state.categories.push_back(std::move(c));
    }
    return state;
  } catch (const json::exception& e) {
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
    d.step = j.at("step").get<std::uint64_t>();
    d.category = j.at("category").get<CategoryId>();
    d.new_category = j.at("new_category").get<bool>();
    auto action = actions.lookup(j.at("action").get<std::string>());
    if (!action) return bad(action.error().message);
    d.action = *action;
    const std::string rule = j.at("rule").get<std::string>();
    bool known = false;
    for (auto r : {SelectionRule::OwnExperience, SelectionRule::Analogy, SelectionRule::Untried,
                   SelectionRule::AllNegative, SelectionRule::Exploration}) {
      if (toString(r) == rule) {
        d.rule = r;
        known = true;
      }
    }
    if (!known) return bad("unknown selection rule '" + rule + "'");
    d.analogy = j.at("analogy").get<CategoryId>();
    d.analogy_similarity = j.at("analogy_similarity").get<double>();
    d.most_similar = j.at("most_similar").get<CategoryId>();
    d.most_similar_similarity = j.at("most_similar_similarity").get<double>();
    return d;
  } catch (const json::exception& e) {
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
      for (auto k : {Event::Kind::Created, Event::Kind::Assigned, Event::Kind::Split,
                     Event::Kind::Merged, Event::Kind::Removed, Event::Kind::WeightsAdapted,
                     Event::Kind::WorldChanged, Event::Kind::Relearned}) {
        if (toString(k) == kind) {
          e.kind = k;
          known = true;
        }
      }
      if (!known) return bad("unknown event '" + kind + "'");
      e.category = je.at("category").get<CategoryId>();
      e.other = je.value("other", kNoCategory);
      if (e.kind == Event::Kind::WeightsAdapted) {
        const std::string cause = je.at("cause").get<std::string>();
        for (auto c : {WeightCause::Merge, WeightCause::Split, WeightCause::Contradiction,
                       WeightCause::Witness}) {
          if (toString(c) == cause) e.cause = c;
        }
        e.attribute = je.at("attribute").get<std::size_t>();
        e.amount = je.at("amount").get<double>();
      }
      events.push_back(e);
    }
    return events;
  } catch (const json::exception& e) {
    return bad(std::string("events: ") + e.what());
  }
}

Result<LearnerState> parseKnowledge(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    return Error{ErrorCode::ParseError, source + ": not valid JSON (" + e.what() + ")"};
  }
  auto state = knowledgeFromJson(j);
  if (!state) return Error{state.error().code, source + ": " + state.error().message};
  return state;
}

}  // namespace hybridcat::io
