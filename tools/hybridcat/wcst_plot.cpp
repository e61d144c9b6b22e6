#include "wcst_plot.h"

#include <filesystem>
#include <fstream>

#include "cli_support.h"
#include "gnuplot.h"

namespace hybridcat::cli {

Status writeWcstPlots(const std::string& directory, const eval::wcst::TestRecord& test) {
  namespace fs = std::filesystem;
  using namespace eval::wcst;
  if (auto error = createOutputDirectory(directory)) return *error;
  const fs::path dir(directory);
  if (test.weights.empty() || test.weights.front().empty()) {
    return Error{ErrorCode::InvalidArgument, "plots need a learner test with its trials kept"};
  }
  {
    std::ofstream weights(dir / "wcst_weights.dat");
    weights << "# card color form number experience rule correct change_noticed\n";
    for (std::size_t t = 0; t < test.trials.size(); ++t) {
      weights << t + 1;
      for (double w : test.weights[t]) weights << ' ' << w;
      const bool noticed = t < test.noticed_change.size() && test.noticed_change[t];
      weights << ' ' << toString(test.trials[t].rule) << ' ' << test.trials[t].correct << ' '
              << noticed << '\n';
    }
    std::ofstream changes(dir / "wcst_rule_changes.dat");
    changes << "# card after which the rule changed, the new rule\n";
    for (std::size_t t = 1; t < test.trials.size(); ++t) {
      if (test.trials[t].category != test.trials[t - 1].category) {
        changes << t << ' ' << toString(test.trials[t].rule) << '\n';
      }
    }
    std::ofstream errors(dir / "wcst_errors.dat");
    errors << "# category rule errors perseverative_errors\n";
    std::size_t category = 0, count = 0, perseverative = 0;
    auto flush = [&](Dimension rule) {
      errors << category + 1 << ' ' << toString(rule) << ' ' << count << ' ' << perseverative
             << '\n';
    };
    for (std::size_t t = 0; t < test.trials.size(); ++t) {
      if (test.trials[t].category != category) {
        flush(test.trials[t - 1].rule);
        category = test.trials[t].category;
        count = perseverative = 0;
      }
      if (!test.trials[t].correct) {
        ++count;
        perseverative += test.score.perseverative[t];
      }
    }
    if (!test.trials.empty()) flush(test.trials.back().rule);
  }
  std::string arrows;
  for (std::size_t t = 1; t < test.trials.size(); ++t) {
    if (test.trials[t].category != test.trials[t - 1].category) {
      arrows += "set arrow from " + std::to_string(t) + ", graph 0 to " + std::to_string(t) +
                ", graph 1 nohead dt 2 lc rgb 'gray40'\n";
    }
  }
  // The learner's side of the same story: the cards whose feedback made it conclude that the
  // rule had changed, a little after the examiner's change when it is quick.
  for (std::size_t t = 0; t < test.noticed_change.size(); ++t) {
    if (test.noticed_change[t]) {
      const std::string card = std::to_string(t + 1);
      arrows += "set arrow from " + card + ", graph 0 to " + card +
                ", graph 1 nohead lw 1.5 lc rgb 'red'\n";
    }
  }
  std::ofstream script(dir / "wcst.gp");
  script << "# Renders the card sorting figures; run from this directory.\n"
         << "set grid\nset key outside right top\n";
  auto render = [&](const std::string& terminal, const std::string& extension) {
    script << "set terminal " << terminal << "\n"
           << "set output 'wcst_weights." << extension << "'\n"
           << "set title 'similarity weights over one test (seed " << test.seed
           << "); dashed: rule changes, labelled with the new rule; red: the learner noticed "
           << "one'\n"
           << "set xlabel 'card'\nset ylabel 'weight'\nset yrange [0:*]\n"
           << "unset arrow\nunset label\n"
           << arrows << "plot 'wcst_weights.dat' using 1:2 with lines lw 2 title 'color', \\\n"
           << "     '' using 1:3 with lines lw 2 title 'form', \\\n"
           << "     '' using 1:4 with lines lw 2 title 'number', \\\n"
           << "     '' using 1:5 with lines lw 2 dt 3 title 'experience', \\\n"
           << "     'wcst_rule_changes.dat' using 1:(0):2 with labels rotate by 90 left "
           << "offset 0.5,0.5 font ',8' notitle, \\\n"
           << "     NaN with lines lw 1.5 lc rgb 'red' title 'change noticed'\n"
           << "set output 'wcst_errors." << extension << "'\n"
           << "set title 'errors per category (seed " << test.seed << ")'\n"
           << "set xlabel 'category (its rule)'\nset ylabel 'errors'\nset yrange [0:*]\n"
           << "unset arrow\nset style data histograms\nset style histogram clustered\n"
           << "set style fill solid 0.8\nset boxwidth 0.8\n"
           << "plot 'wcst_errors.dat' using 3:xtic(sprintf('%d %s', $1, strcol(2))) title "
           << "'errors', '' using 4 title 'perseverative errors'\n"
           << "unset style data\nset output\n";
  };
  render("pngcairo size 1000,480 font 'sans,10'", "png");
  render("svg size 1000,480 font 'sans,10'", "svg");
  script.close();
  if (!script) return Error{ErrorCode::IoError, (dir / "wcst.gp").string() + ": cannot write"};
  return runGnuplot(dir.string(), "wcst.gp");
}

}  // namespace hybridcat::cli
