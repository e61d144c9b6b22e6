#include "hybridcat/io/knowledge_dot.h"

#include <algorithm>
#include <sstream>

#include "hybridcat/core/format.h"

namespace hybridcat::io {
namespace {

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

}  // namespace

std::string knowledgeDot(const knowledge::Learner& learner,
                         double min_similarity,
                         std::span<const FadedCategory> faded,
                         const std::string& title) {
  using namespace knowledge;
  std::ostringstream dot;
  dot << "graph knowledge {\n"
      << "  graph [rankdir=TB, fontname=\"sans\", nodesep=0.3, ranksep=0.6];\n";
  // A task's name is a name (no quotes or separators), so it needs no escaping.
  if (!title.empty()) dot << "  label=\"" << title << "\";\n  labelloc=t;\n";
  dot << "  node [fontname=\"sans\", fontsize=10];\n  edge [fontname=\"sans\", fontsize=9];\n";
  const Schema& schema = learner.schema();
  const auto ids = learner.categoryIds();
  for (CategoryId id : ids) {
    const Category& c = *learner.findCategory(id);
    std::string cat = "s";
    cat += std::to_string(id);
    dot << "  " << cat << " [shape=doublecircle, style=filled, fillcolor=\"gray80\", label=\"s"
        << id << "\\n"
        << c.objects << " obj.\"];\n";
    for (std::size_t f = 0; f < schema.featureCount(); ++f) {
      std::string feature = cat;
      feature += "_f";
      feature += std::to_string(f);
      dot << "  " << feature
          << " [shape=box, style=\"rounded,filled\", fillcolor=\"gray95\", label=\""
          << escape(schema.feature(f).name) << "\"];\n  " << cat << " -- " << feature << ";\n";
      for (std::size_t v = 0; v < c.features[f].size(); ++v) {
        const IntervalVector& vector = c.features[f][v];
        std::string table = feature;
        table += "_v";
        table += std::to_string(v);
        dot << "  " << table << " [shape=plain, label=<<table border=\"0\" cellborder=\"1\" "
            << "cellspacing=\"0\" cellpadding=\"2\">";
        for (std::size_t k = 0; k < vector.bounds.size(); ++k) {
          dot << "<tr><td>" << escape(schema.feature(f).characteristics[k]) << "</td><td>"
              << formatNumber(vector.bounds[k].lower, 2) << "</td><td>"
              << formatNumber(vector.bounds[k].upper, 2) << "</td></tr>";
        }
        dot << "</table>>];\n  " << feature << " -- " << table << " [label=\"" << vector.count
            << "/" << c.objects << "\"];\n";
      }
    }
    std::string experience = cat;
    experience += "_e";
    std::string label = "experience";
    for (ActionId a = 0; a < c.experiences.size(); ++a) {
      if (c.experiences[a] != Experience::None) {
        label += "\\n" + learner.actions().name(a) + ": " + std::string(toString(c.experiences[a]));
      }
    }
    dot << "  " << experience << " [shape=box, style=rounded, label=\"" << label << "\"];\n  "
        << cat << " -- " << experience << ";\n";
  }
  for (std::size_t i = 0; i < ids.size(); ++i) {
    for (std::size_t j = i + 1; j < ids.size(); ++j) {
      const double s = learner.similarity(ids[i], ids[j]);
      if (s < min_similarity) continue;
      dot << "  s" << ids[i] << " -- s" << ids[j] << " [style=dashed, color=\"steelblue\", "
          << "constraint=false, label=\"" << formatNumber(s, 2) << "\"];\n";
    }
  }
  if (!faded.empty()) {
    const std::size_t drawn = std::min(faded.size(), kFadedDrawn);
    dot << "  subgraph cluster_faded {\n    label=\"forgotten, unseen too long: " << faded.size()
        << (faded.size() == 1 ? " category" : " categories")
        << (drawn < faded.size() ? ", the latest " + std::to_string(drawn) + " drawn" : "")
        << "\";\n    style=dashed; color=\"gray60\"; fontcolor=\"gray40\";\n";
    for (const FadedCategory& gone : faded.subspan(faded.size() - drawn)) {
      dot << "    faded" << gone.id << "_" << gone.step
          << " [shape=circle, style=dashed, color=\"gray60\", fontcolor=\"gray40\", label=\"s"
          << gone.id << "\\n"
          << gone.objects << " obj.\\nfaded at " << gone.step << "\"];\n";
    }
    dot << "  }\n";
  }
  dot << "}\n";
  return dot.str();
}

}  // namespace hybridcat::io
