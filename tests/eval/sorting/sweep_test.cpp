#include "hybridcat/eval/sorting/sweep.h"

#include <gtest/gtest.h>

#include <sstream>

namespace hybridcat::eval::sorting {
namespace {

SweepOptions smallSweep() {
  SweepOptions options;
  options.theta_mc = {0.3, 0.9};
  options.delta_aw = {0.0, 0.05};
  options.base.permutations = 4;
  options.base.baseline = std::nullopt;
  return options;
}

TEST(Sweep, CellsComeInGridOrderAndMatchTheirOwnExperiment) {
  const SweepOptions options = smallSweep();
  const auto cells = runSweep(options).value();
  ASSERT_EQ(cells.size(), 2u * 2u * 2u);
  EXPECT_EQ(cells[0].variant, SortingVariant::Exact);
  EXPECT_EQ(cells[4].variant, SortingVariant::Uncertain);
  EXPECT_EQ(cells[1].theta_mc, 0.3);
  EXPECT_EQ(cells[1].delta_aw, 0.05);
  EXPECT_EQ(cells[2].theta_mc, 0.9);
  // A cell is the sort experiment with the grid's values, run alone.
  SortExperimentOptions alone = options.base;
  alone.scenario.variant = SortingVariant::Uncertain;
  alone.learner.theta_mc = 0.9;
  alone.learner.delta_aw = 0.0;
  const auto summary = runSortExperiment(alone).value().summary;
  EXPECT_EQ(cells[6].summary.wrong_actions.median, summary.wrong_actions.median);
  EXPECT_EQ(cells[6].summary.reached_fraction, summary.reached_fraction);
}

TEST(Sweep, RefusesAnEmptyOrOutOfRangeGrid) {
  SweepOptions options = smallSweep();
  options.theta_mc = {};
  EXPECT_FALSE(runSweep(options).ok());
  options.theta_mc = {2.0};
  EXPECT_FALSE(runSweep(options).ok());
  options.theta_mc = {0.3};
  options.delta_aw = {-0.1};
  EXPECT_FALSE(runSweep(options).ok());
}

TEST(Sweep, RangeIncludesTheLastValue) {
  const auto values = SweepOptions::range(0.0, 0.1, 0.025);
  ASSERT_EQ(values.size(), 5u);
  EXPECT_DOUBLE_EQ(values.back(), 0.1);
}

TEST(Sweep, GoodInEveryVariantNeedsEveryVariantsCellGood) {
  std::vector<SweepCell> cells(4);
  cells[0].summary.reached_fraction = 1.0;   // variant 1, cell 1
  cells[1].summary.reached_fraction = 0.95;  // variant 1, cell 2
  cells[2].summary.reached_fraction = 0.9;   // variant 2, cell 1: exactly the bound
  cells[3].summary.reached_fraction = 0.5;   // variant 2, cell 2
  EXPECT_EQ(goodInEveryVariant(cells, 2), (std::vector<bool>{true, false}));
}

TEST(Sweep, CsvHasAHeaderAndALinePerCellWithUnreachedPercentilesEmpty) {
  SweepCell cell;
  cell.theta_mc = 0.5;
  cell.delta_aw = 0.025;
  cell.variant = SortingVariant::Uncertain;
  cell.summary.runs = 3;
  cell.summary.reached_fraction = 0.5;
  cell.summary.steps_to_desired = {std::numeric_limits<double>::infinity(), 12, 40, 3};
  std::ostringstream out;
  writeSweepCsv({cell}, out);
  std::istringstream lines(out.str());
  std::string header, row, extra;
  std::getline(lines, header);
  std::getline(lines, row);
  EXPECT_FALSE(std::getline(lines, extra));
  EXPECT_EQ(header.rfind("variant,theta_mc,delta_aw,runs,reached_fraction,", 0), 0u);
  EXPECT_EQ(row.rfind("uncertain,0.5,0.025,3,0.5,,12,40,", 0), 0u) << row;
}

}  // namespace
}  // namespace hybridcat::eval::sorting
