#include "hybridcat/session/describe.h"

#include <algorithm>

#include "hybridcat/core/format.h"

namespace hybridcat::session {
namespace {

std::string id(knowledge::CategoryId category) { return std::to_string(category); }

}  // namespace

std::string explainDecision(const knowledge::Decision& d, const ActionSet& actions) {
  std::string out = "category " + id(d.category);
  out.append(d.new_category ? " (new)" : "").append(" -> ").append(actions.name(d.action));
  out.append(" by ").append(toString(d.rule));
  if (d.rule == knowledge::SelectionRule::Analogy) {
    out.append(" with category ").append(id(d.analogy));
    out.append(" (similarity ").append(formatNumber(d.analogy_similarity, 3)).append(")");
  } else if (d.most_similar != knowledge::kNoCategory) {
    out.append("; most similar: category ").append(id(d.most_similar));
    out.append(" (").append(formatNumber(d.most_similar_similarity, 3)).append(")");
  }
  return out;
}

std::string describeFeatures(std::span<const double> values, const Schema& schema) {
  std::string out;
  for (std::size_t f = 0; f < schema.featureCount(); ++f) {
    out.append(f ? "; " : "").append(schema.feature(f).name).append(":");
    for (std::size_t c = 0; c < schema.width(f); ++c) {
      out.append(" ").append(schema.feature(f).characteristics[c]).append(" ");
      out.append(formatNumber(values[schema.offset(f) + c], 2));
    }
  }
  return out;
}

std::string describeEvents(std::span<const knowledge::Event> events) {
  using Kind = knowledge::Event::Kind;
  // A world change that starts the categories again removes all of them: one line says so,
  // not one removal per category.
  std::size_t removed_by_change = 0;
  const bool world_changed = std::any_of(
      events.begin(), events.end(), [](const auto& e) { return e.kind == Kind::WorldChanged; });
  if (world_changed) {
    removed_by_change = static_cast<std::size_t>(std::count_if(
        events.begin(), events.end(), [](const auto& e) { return e.kind == Kind::Removed; }));
  }
  std::string out;
  knowledge::CategoryId faded = knowledge::kNoCategory;
  for (const knowledge::Event& e : events) {
    std::string text;
    if (e.kind == Kind::Removed && removed_by_change > 0) continue;
    if (e.kind == Kind::Removed && e.category == faded) continue;  // said by "faded"
    switch (e.kind) {
      case Kind::Split:
        text = "split off into " + id(e.category) + " from " + id(e.other);
        break;
      case Kind::Merged:
        text = "merged " + id(e.other) + " into " + id(e.category);
        break;
      case Kind::Removed:
        text = "removed " + id(e.category);
        break;
      case Kind::WeightsAdapted:
        text = "weights adapted (" + std::string(toString(e.cause)) + ")";
        break;
      case Kind::WorldChanged:
        text = removed_by_change > 0
                   ? "the world changed: " + std::to_string(removed_by_change) +
                         " categories removed, category " + id(e.category) + " starts again"
                   : std::string("the world changed: experiences forgotten");
        break;
      case Kind::Relearned:
        text = "contradicted: " + id(e.category) + " relearns";
        break;
      case Kind::Doubted:
        text = "held as a possible lapse: " + id(e.category) + " keeps its experience";
        break;
      case Kind::Faded:
        faded = e.category;
        text = "faded: " + id(e.category) + " unseen too long, forgotten with its " +
               std::to_string(static_cast<std::int64_t>(e.amount)) +
               (e.amount == 1.0 ? " object" : " objects");
        break;
      default:
        continue;
    }
    out.append(out.empty() ? "; " : ", ").append(text);
  }
  return out;
}

}  // namespace hybridcat::session
