// Every enum of the library whose names appear in files, tables or messages reads them from one
// table (core/enum_names.h). These checks hold for each table: every value has exactly one
// name, no name is used twice, and toString() and fromString() agree in both directions.

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "hybridcat/core/enum_names.h"
#include "hybridcat/core/error.h"
#include "hybridcat/eval/run_record.h"
#include "hybridcat/eval/sorting/scenario.h"
#include "hybridcat/eval/wcst/agents.h"
#include "hybridcat/eval/wcst/cards.h"
#include "hybridcat/knowledge/decision.h"
#include "hybridcat/knowledge/experience.h"
#include "hybridcat/knowledge/learner_options.h"
#include "hybridcat/render/color_classes.h"
#include "hybridcat/render/scene.h"
#include "hybridcat/vision/feature_extractor.h"
#include "hybridcat/vision/segmentation.h"

namespace hybridcat {
namespace {

template <typename Enum>
void expectOneNameEach(std::size_t value_count) {
  const auto& table = enumNames(Enum{});
  std::set<std::string_view> names;
  std::set<Enum> values;
  for (const auto& [value, name] : table.entries) {
    EXPECT_TRUE(names.insert(name).second) << table.what << ": '" << name << "' twice";
    EXPECT_TRUE(values.insert(value).second) << table.what << ": a value named twice";
    EXPECT_EQ(table.name(value), name);
    EXPECT_EQ(toString(value), name) << table.what;
    const auto parsed = fromString<Enum>(name);
    ASSERT_TRUE(parsed.ok()) << table.what << ": " << name;
    EXPECT_EQ(*parsed, value) << table.what << ": " << name;
  }
  // Each value from 0 to value_count - 1 appears: an enumerator added without a name fails.
  for (std::size_t v = 0; v < value_count; ++v) {
    EXPECT_TRUE(values.count(static_cast<Enum>(v))) << table.what << ": value " << v;
  }
  EXPECT_EQ(values.size(), value_count) << table.what;
  const auto unknown = fromString<Enum>("no-such-name");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find(std::string(table.what)), std::string::npos);
}

TEST(EnumTables, CoreAndKnowledge) {
  expectOneNameEach<ErrorCode>(6);
  expectOneNameEach<knowledge::SelectionRule>(6);
  expectOneNameEach<knowledge::WeightCause>(4);
  expectOneNameEach<knowledge::Event::Kind>(10);
  expectOneNameEach<knowledge::Reward>(3);
  expectOneNameEach<knowledge::Experience>(4);
}

TEST(EnumTables, LearnerOptions) {
  using namespace knowledge;
  expectOneNameEach<FitTieRule>(3);
  expectOneNameEach<SharedNegative>(2);
  expectOneNameEach<DistinctPositives>(2);
  expectOneNameEach<MergeConflict>(3);
  expectOneNameEach<UntriedChoice>(4);
  expectOneNameEach<Contradiction>(3);
  expectOneNameEach<WorldChange>(2);
  expectOneNameEach<ChangeDetection>(2);
  expectOneNameEach<WorldChangeCategories>(2);
  expectOneNameEach<MergeCheck>(3);
  expectOneNameEach<MergeSpan>(2);
  expectOneNameEach<FitTest>(3);
  expectOneNameEach<Volatility>(2);
  expectOneNameEach<Decay>(2);
  expectOneNameEach<WorldChangeWeights>(2);
  expectOneNameEach<WeightEvidence>(3);
  expectOneNameEach<AnalogyFrom>(2);
  expectOneNameEach<MergeAdaption>(2);
  expectOneNameEach<FeatureSimilarity>(4);
  expectOneNameEach<MergeEvidence>(4);
  expectOneNameEach<AnalogyRule>(2);
}

TEST(EnumTables, RenderVisionAndEvaluation) {
  expectOneNameEach<render::ObjectKind>(4);
  expectOneNameEach<render::Background>(4);
  expectOneNameEach<render::ColorClass>(5);
  expectOneNameEach<render::Palette>(2);
  expectOneNameEach<vision::ColorInputs>(2);
  expectOneNameEach<vision::SegmentationMode>(2);
  expectOneNameEach<eval::WrongCause>(eval::kWrongCauseCount);
  expectOneNameEach<eval::sorting::SortingType>(eval::sorting::kSortingTypeCount);
  expectOneNameEach<eval::sorting::SortingVariant>(4);
  expectOneNameEach<eval::wcst::Dimension>(eval::wcst::kDimensionCount);
  expectOneNameEach<eval::wcst::AgentKind>(3);
  expectOneNameEach<eval::wcst::KeyCards>(2);
}

}  // namespace
}  // namespace hybridcat
