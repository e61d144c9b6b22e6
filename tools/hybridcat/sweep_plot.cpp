#include "sweep_plot.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_support.h"
#include "gnuplot.h"

namespace hybridcat::cli {
namespace {

std::string number(double value) {
  if (!std::isfinite(value)) return "";
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

Status writeSweepOutputs(const std::string& directory,
                         const eval::sorting::SweepOptions& options,
                         const std::vector<eval::sorting::SweepCell>& cells,
                         const Provenance& provenance) {
  namespace fs = std::filesystem;
  if (auto error = createOutputDirectory(directory)) return *error;
  const fs::path dir(directory);

  {
    std::ofstream csv(dir / "sweep.csv");
    csv << provenanceComment(provenance) << '\n';
    eval::sorting::writeSweepCsv(cells, csv);
    if (!csv) return Error{ErrorCode::IoError, (dir / "sweep.csv").string() + ": cannot write"};
  }

  // Point data per variant: reached in every order (dots) and not (crosses).
  const std::size_t nt = options.theta_mc.size();
  const std::size_t nd = options.delta_aw.size();
  for (std::size_t v = 0; v < options.variants.size(); ++v) {
    std::ofstream dots(
        dir / ("sweep_" + std::string(eval::sorting::toString(options.variants[v])) + ".dat"));
    dots << "# theta_mc delta_aw median_reached steps_to_desired_median reached_fraction\n";
    for (std::size_t i = 0; i < nt * nd; ++i) {
      const auto& cell = cells[v * nt * nd + i];
      // The median run reached the desired categories exactly when the median is finite.
      const bool reached = std::isfinite(cell.summary.steps_to_desired.median);
      dots << cell.theta_mc << ' ' << cell.delta_aw << ' ' << (reached ? 1 : 0) << ' '
           << (reached ? number(cell.summary.steps_to_desired.median) : std::string("NaN")) << ' '
           << cell.summary.reached_fraction << '\n';
    }
  }
  // Outline of the good region: the edges between good cells and the rest.
  const auto good = eval::sorting::goodInEveryVariant(cells, options.variants.size());
  const double dt = nt > 1 ? options.theta_mc[1] - options.theta_mc[0] : 0.05;
  const double dd = nd > 1 ? options.delta_aw[1] - options.delta_aw[0] : 0.025;
  {
    std::ofstream edges(dir / "sweep_outline.dat");
    edges << "# x y dx dy: edges of the region good in every variant\n";
    auto is_good = [&](long t, long d) {
      return t >= 0 && d >= 0 && t < static_cast<long>(nt) && d < static_cast<long>(nd) &&
             good[static_cast<std::size_t>(t) * nd + static_cast<std::size_t>(d)];
    };
    for (long t = 0; t < static_cast<long>(nt); ++t) {
      for (long d = 0; d < static_cast<long>(nd); ++d) {
        if (!is_good(t, d)) continue;
        const double x = options.theta_mc[static_cast<std::size_t>(t)];
        const double y = options.delta_aw[static_cast<std::size_t>(d)];
        if (!is_good(t - 1, d)) edges << x - dt / 2 << ' ' << y - dd / 2 << " 0 " << dd << '\n';
        if (!is_good(t + 1, d)) edges << x + dt / 2 << ' ' << y - dd / 2 << " 0 " << dd << '\n';
        if (!is_good(t, d - 1)) edges << x - dt / 2 << ' ' << y - dd / 2 << ' ' << dt << " 0\n";
        if (!is_good(t, d + 1)) edges << x - dt / 2 << ' ' << y + dd / 2 << ' ' << dt << " 0\n";
      }
    }
    edges << "NaN NaN NaN NaN\n";  // keeps the file plottable when the region is empty
  }

  const std::size_t panels = options.variants.size();
  std::ofstream script(dir / "sweep.gp");
  script << "# Renders the parameter-sensitivity figure; run from this directory.\n"
         << "set xlabel 'theta_{mc}'\nset ylabel 'delta_{aw}'\n"
         << "set xrange [" << options.theta_mc.front() - dt << ':' << options.theta_mc.back() + dt
         << "]\n"
         << "set yrange [" << options.delta_aw.front() - dd << ':' << options.delta_aw.back() + dd
         << "]\n"
         << "set cblabel 'objects until the desired categories (median)'\n"
         << "set palette defined (0 '#1a9850', 0.5 '#fee08b', 1 '#d73027')\n"
         << "set key off\nset grid\n";
  auto render = [&](const std::string& terminal, const std::string& file) {
    script << "set terminal " << terminal << "\nset output '" << file << "'\n"
           << "set multiplot layout 1," << panels
           << " title 'hybridcat sweep: " << options.base.permutations
           << " orders per cell; cross: the median run does not reach the desired "
           << "categories; outline: reached in 90% of orders in every variant'\n";
    for (std::size_t v = 0; v < panels; ++v) {
      const std::string name(eval::sorting::toString(options.variants[v]));
      script << "set title '" << name << " features'\n"
             << "plot 'sweep_" << name << ".dat' using 1:($3==0?$2:NaN) with points pt 2 ps 1 "
             << "lc rgb '#d73027', \\\n"
             << "     'sweep_" << name
             << ".dat' using 1:($3==1?$2:NaN):4 with points pt 7 ps 1.2 lc palette, \\\n"
             << "     'sweep_outline.dat' using 1:2:3:4 with vectors nohead lw 2 lc rgb 'black'\n";
    }
    script << "unset multiplot\nset output\n";
  };
  const int width = 560 * static_cast<int>(panels);
  render("pngcairo size " + std::to_string(width) + ",520 font 'sans,10'", "sweep.png");
  render("svg size " + std::to_string(width) + ",520 font 'sans,10'", "sweep.svg");
  script.close();
  if (!script) return Error{ErrorCode::IoError, (dir / "sweep.gp").string() + ": cannot write"};

  if (auto status = runGnuplot(dir.string(), "sweep.gp"); !status) return status;
  return Ok{};
}

}  // namespace hybridcat::cli
