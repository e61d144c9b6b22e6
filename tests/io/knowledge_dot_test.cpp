#include "hybridcat/io/knowledge_dot.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace hybridcat::io {
namespace {

using namespace knowledge;

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// Two categories that failed their first actions: a red apple and a yellow block.
Learner twoCategories() {
  Learner learner = Learner::create(Schema::sortingScenario(), ActionSet::sortingScenario(),
                                    LearnerOptions::defaults(), 3)
                        .value();
  for (const std::vector<double>& object :
       {std::vector<double>{1, 0, 0, 0, 1, 0}, std::vector<double>{0, 0, 1, 0, 0, 1}}) {
    const Decision d = learner.perceive(object).value();
    EXPECT_TRUE(learner.reward(d, Reward::Negative).ok());
  }
  return learner;
}

TEST(KnowledgeDot, ANodePerCategoryItsFeaturesAndItsExperience) {
  const Learner learner = twoCategories();
  ASSERT_EQ(learner.categoryCount(), 2u);
  const std::string dot = knowledgeDot(learner, 1.0);
  EXPECT_EQ(dot.rfind("graph knowledge {", 0), 0u);
  EXPECT_EQ(dot.back(), '\n');
  EXPECT_EQ(count(dot, "shape=doublecircle"), 2u);
  EXPECT_EQ(count(dot, "label=\"color\""), 2u);
  EXPECT_EQ(count(dot, "label=\"shape\""), 2u);
  EXPECT_NE(dot.find("<td>red</td><td>1</td><td>1</td>"), std::string::npos);
  // The two are far apart: no similarity edge at a threshold of 1, one at -1.
  EXPECT_EQ(count(dot, "style=dashed"), 0u);
  EXPECT_EQ(count(knowledgeDot(learner, -1.0), "style=dashed"), 1u);
}

TEST(KnowledgeDot, FadedCategoriesAreDrawnApartTheLatestOnes) {
  const Learner learner = twoCategories();
  EXPECT_EQ(knowledgeDot(learner, 1.0).find("cluster_faded"), std::string::npos);
  std::vector<FadedCategory> faded;
  for (std::uint64_t k = 1; k <= kFadedDrawn + 3; ++k) faded.push_back({100 + k, 1, 10 * k});
  const std::string dot = knowledgeDot(learner, 1.0, faded);
  EXPECT_EQ(count(dot, "subgraph cluster_faded"), 1u);
  EXPECT_NE(dot.find("15 categories, the latest 12 drawn"), std::string::npos);
  EXPECT_EQ(count(dot, "faded at "), kFadedDrawn);
  EXPECT_EQ(dot.find("label=\"s101\\n"), std::string::npos);  // among the oldest, not drawn
  EXPECT_NE(dot.find("label=\"s115\\n1 obj.\\nfaded at 150\""), std::string::npos);
  // The live categories are drawn as before.
  EXPECT_EQ(count(dot, "shape=doublecircle"), 2u);
}

}  // namespace
}  // namespace hybridcat::io
