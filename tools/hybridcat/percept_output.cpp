#include "percept_output.h"

#include <algorithm>
#include <iomanip>
#include <iterator>
#include <numeric>
#include <ostream>
#include <sstream>

namespace hybridcat::cli {

void printPercept(std::ostream& out,
                  const std::string& name,
                  const vision::Percept& percept,
                  const Schema& schema) {
  out << name;
  if (percept.segmentation.competing > 0) {
    out << "  (warning: " << percept.segmentation.competing
        << " other object-like region(s) competed; the largest was taken)";
  }
  if (percept.segmentation.solidity < vision::kSeveralObjectsSolidity) {
    out << "  (warning: its outline is far from convex, solidity " << std::fixed
        << std::setprecision(2) << percept.segmentation.solidity
        << ": possibly several touching objects, or one partly hidden)";
  }
  out << "\n";
  for (std::size_t f = 0; f < schema.featureCount(); ++f) {
    const Feature& feature = schema.feature(f);
    // The network's classes; `unknown`, a value for the learner, is said before them.
    std::vector<std::size_t> order(percept.percentages[f].size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return percept.percentages[f][a] > percept.percentages[f][b];
    });
    std::ostringstream classes;
    if (f < percept.unknown.size() && percept.unknown[f]) classes << "  unknown, nearest:";
    for (std::size_t c : order) {
      classes << "  " << feature.characteristics[c] << " " << std::fixed << std::setprecision(1)
              << 100.0 * percept.percentages[f][c] << "%";
    }
    std::ostringstream inputs;
    for (float v : percept.inputs[f]) inputs << " " << std::fixed << std::setprecision(3) << v;
    if (f < percept.novelty.size() && percept.novelty[f]) {
      inputs << "  novelty " << std::fixed << std::setprecision(2) << *percept.novelty[f];
    }
    out << "  " << std::left << std::setw(6) << feature.name << classes.str() << "\n"
        << "  " << std::setw(6) << ""
        << "  inputs:" << inputs.str() << "\n";
  }
}

std::string perceptCaption(const vision::Perception& perception, const vision::Percept& percept) {
  std::string caption;
  for (std::size_t f = 0; f < percept.percentages.size(); ++f) {
    if (!caption.empty()) caption += " ";
    if (f < percept.unknown.size() && percept.unknown[f]) {
      caption += "unknown";
      continue;
    }
    const auto& p = percept.percentages[f];
    const auto best =
        static_cast<std::size_t>(std::distance(p.begin(), std::max_element(p.begin(), p.end())));
    caption += perception.channels().at(f).classifier.labels().at(best);
  }
  return caption;
}

}  // namespace hybridcat::cli
