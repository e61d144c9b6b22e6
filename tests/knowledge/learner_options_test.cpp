#include "hybridcat/knowledge/learner_options.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace hybridcat::knowledge {
namespace {

TEST(LearnerOptions, PresetsAreValidAndDiffer) {
  EXPECT_FALSE(LearnerOptions::defaults().validate());
  EXPECT_FALSE(LearnerOptions::reference().validate());
  EXPECT_NE(LearnerOptions::defaults(), LearnerOptions::reference());
  EXPECT_EQ(LearnerOptions::preset("reference").value(), LearnerOptions::reference());
  EXPECT_FALSE(LearnerOptions::relearning().validate());
  EXPECT_NE(LearnerOptions::relearning(), LearnerOptions::defaults());
  EXPECT_EQ(LearnerOptions::preset("relearning").value(), LearnerOptions::relearning());
  for (const auto& name : LearnerOptions::presetNames()) {
    EXPECT_TRUE(LearnerOptions::preset(name).ok()) << name;
  }
  EXPECT_FALSE(LearnerOptions::preset("fancy").ok());
}

TEST(LearnerOptions, ReferenceKeepsThePapersWeightAdaption) {
  const auto reference = LearnerOptions::reference();
  EXPECT_EQ(reference.weight_evidence, WeightEvidence::PaperCases);
  EXPECT_EQ(reference.world_change_weights, WorldChangeWeights::Keep);
  EXPECT_EQ(reference.theta_wc, 1.0);
}

TEST(LearnerOptions, ReferenceIsTheLiteralReading) {
  const auto reference = LearnerOptions::reference();
  EXPECT_EQ(reference.shared_negative, SharedNegative::Agreement);
  EXPECT_EQ(reference.distinct_positives, DistinctPositives::Ignore);
  EXPECT_EQ(reference.merge_conflict, MergeConflict::KeepLarger);
  EXPECT_EQ(reference.rho_ra, 0.0);
  EXPECT_EQ(reference.theta_mf, 0.3);
}

TEST(LearnerOptions, ValidateNamesTheField) {
  LearnerOptions options;
  options.theta_mc = 1.5;
  auto error = options.validate();
  ASSERT_TRUE(error);
  EXPECT_NE(error->message.find("theta_mc"), std::string::npos);

  options = {};
  options.delta_aw = -0.1;
  error = options.validate();
  ASSERT_TRUE(error);
  EXPECT_NE(error->message.find("delta_aw"), std::string::npos);

  options = {};
  options.rho_ra = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(options.validate());
}

TEST(Parameters, SetAndGetByName) {
  LearnerOptions options;
  ASSERT_TRUE(setParameter(options, "theta_mc", "0.45").ok());
  EXPECT_DOUBLE_EQ(options.theta_mc, 0.45);
  ASSERT_TRUE(setParameter(options, "merge_conflict", "keep-larger").ok());
  EXPECT_EQ(options.merge_conflict, MergeConflict::KeepLarger);
  EXPECT_EQ(getParameter(options, "merge_conflict").value(), "keep-larger");
  EXPECT_EQ(getParameter(options, "theta_mc").value(), "0.45");
}

TEST(Parameters, BadValuesLeaveOptionsUnchanged) {
  LearnerOptions options;
  const LearnerOptions before = options;
  EXPECT_FALSE(setParameter(options, "theta_mc", "2").ok());
  EXPECT_FALSE(setParameter(options, "theta_mc", "abc").ok());
  EXPECT_FALSE(setParameter(options, "fit_tie", "biggest").ok());
  auto unknown = setParameter(options, "theta_xx", "0.1");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("theta_xx"), std::string::npos);
  EXPECT_EQ(options, before);
}

TEST(Parameters, RegistryListsEveryOption) {
  const auto& parameters = learnerParameters();
  ASSERT_EQ(parameters.size(), 50u);
  EXPECT_EQ(parameters[0].name, "rho_ra");
  for (const auto& p : parameters) {
    EXPECT_TRUE(getParameter(LearnerOptions{}, p.name).ok()) << p.name;
    if (!p.numeric) {
      EXPECT_GE(p.choices.size(), 2u) << p.name;
    }
  }
}

TEST(Parameters, WorldChangeOptionsActOnlyWhereAChangeForgets) {
  LearnerOptions options = LearnerOptions::reference();  // world_change=keep-others
  EXPECT_FALSE(applyAssignments(options, {"change_detection=surprise"}).ok());
  EXPECT_FALSE(applyAssignments(options, {"world_change_categories=restart"}).ok());
  EXPECT_TRUE(applyAssignments(options, {"world_change=forget-all", "change_detection=surprise",
                                         "change_hazard=0.05", "world_change_categories=restart"})
                  .ok());
  EXPECT_EQ(options.change_hazard, 0.05);
  LearnerOptions defaults = LearnerOptions::defaults();
  const auto refused =
      applyAssignments(defaults, {"change_detection=contradiction", "change_hazard=0.1"});
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("change_detection=surprise"), std::string::npos);
  EXPECT_FALSE(applyAssignments(defaults, {"change_hazard=0"}).ok());
  EXPECT_FALSE(applyAssignments(defaults, {"change_hazard=0.6"}).ok());
  EXPECT_FALSE(
      applyAssignments(defaults, {"change_detection=contradiction", "change_attention=weights"})
          .ok());
  EXPECT_EQ(defaults.change_attention, ChangeAttention::Hypotheses);
  EXPECT_FALSE(
      applyAssignments(defaults, {"change_detection=contradiction", "change_alternative=even-odds"})
          .ok());
  EXPECT_FALSE(
      applyAssignments(defaults, {"untried_choice=unclaimed-first", "untried_ties=uniform"}).ok());
  ASSERT_TRUE(applyAssignments(defaults, {"change_attention=weights"}).ok());
  EXPECT_EQ(defaults.change_attention, ChangeAttention::Weights);
  EXPECT_FALSE(applyAssignments(defaults, {"change_attention=features"}).ok());
}

TEST(LearnerOptions, ReferenceNoticesChangesOnlyByContradiction) {
  const auto reference = LearnerOptions::reference();
  EXPECT_EQ(reference.change_detection, ChangeDetection::Contradiction);
  EXPECT_EQ(reference.world_change_categories, WorldChangeCategories::Keep);
  EXPECT_EQ(LearnerOptions::defaults().change_detection, ChangeDetection::Surprise);
  EXPECT_EQ(LearnerOptions::defaults().world_change_categories, WorldChangeCategories::Restart);
}

TEST(Parameters, AssignmentsAreCheckedAsAWhole) {
  LearnerOptions options = LearnerOptions::reference();  // world_change=keep-others
  const LearnerOptions before = options;
  const auto inert = applyAssignments(options, {"theta_wc=0.5"});
  ASSERT_FALSE(inert.ok());
  EXPECT_NE(inert.error().message.find("theta_wc acts only with world_change=forget-all"),
            std::string::npos)
      << inert.error().message;
  EXPECT_EQ(options, before);
  // Set together, in either order, they act.
  ASSERT_TRUE(applyAssignments(options, {"theta_wc=0.5", "world_change=forget-all"}).ok());
  EXPECT_EQ(options.theta_wc, 0.5);
  EXPECT_EQ(options.world_change, WorldChange::ForgetAll);
  EXPECT_FALSE(applyAssignments(options, {"theta_mc"}).ok());
  EXPECT_FALSE(applyAssignments(options, {"analogy_tau=0.2"}).ok());  // needs evidence-vote
  for (const ParameterInfo& p : learnerParameters()) EXPECT_FALSE(p.group.empty()) << p.name;
}

TEST(Parameters, EveryReadingParsesByItsTable) {
  EXPECT_EQ(fromString<MergeEvidence>("shared-positive").value(), MergeEvidence::SharedPositive);
  EXPECT_EQ(fromString<WorldChange>("forget-all").value(), WorldChange::ForgetAll);
  const auto unknown = fromString<AnalogyRule>("nearest");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("unknown analogy_rule 'nearest'"), std::string::npos);
}

}  // namespace
}  // namespace hybridcat::knowledge
