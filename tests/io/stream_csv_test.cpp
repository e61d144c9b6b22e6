#include "hybridcat/io/stream_csv.h"

#include <gtest/gtest.h>

#include <sstream>

#include "hybridcat/eval/sorting/scenario.h"

namespace hybridcat::io {
namespace {

Result<ObjectStream> parse(const std::string& text) {
  std::istringstream in(text);
  return readStreamCsv(in, "test.csv");
}

void expectError(const std::string& text, const std::string& fragment) {
  auto stream = parse(text);
  ASSERT_FALSE(stream.ok()) << text;
  EXPECT_EQ(stream.error().code, ErrorCode::ParseError);
  EXPECT_NE(stream.error().message.find(fragment), std::string::npos) << stream.error().message;
}

TEST(StreamCsv, RoundTripsExactly) {
  Rng rng(3);
  eval::sorting::SortingScenarioOptions options;
  options.variant = eval::sorting::SortingVariant::Uncertain;
  options.objects = 40;
  const auto stream = eval::sorting::makeSortingMultiset(options, rng).value();
  std::ostringstream out;
  writeStreamCsv(out, stream);
  auto back = parse(out.str());
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, stream);
}

TEST(StreamCsv, GradedRewardsRoundTripAndReadAsTheSupervisorGivesThem) {
  Rng rng(3);
  eval::sorting::SortingScenarioOptions options;
  options.objects = 12;
  options.second_best = 0.5;
  const auto stream = eval::sorting::makeSortingMultiset(options, rng).value();
  std::ostringstream out;
  writeStreamCsv(out, stream);
  EXPECT_NE(out.str().find(",correct_action,rewards\n"), std::string::npos) << out.str();
  // A red apple belongs in the fruit basket; its second-best action is the rubbish bin.
  EXPECT_NE(out.str().find("red-apple,1,0,0,0,1,0,fruit-basket,rubbish-bin=0.5\n"),
            std::string::npos)
      << out.str();
  auto back = parse(out.str());
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, stream);
  const StreamItem& apple = back->items.front();
  EXPECT_EQ(rewardOf(apple, apple.correct_action), 1.0);
  EXPECT_EQ(rewardOf(apple, 2), 0.5);
  EXPECT_EQ(rewardOf(apple, 0), -1.0);

  // A row may leave its rewards to the defaults; entries name only what differs.
  auto mixed = parse("# actions: a,b,c\nx_p,correct_action,rewards\n1,a,\n0,b,a=0.25; c=-0.5\n");
  ASSERT_TRUE(mixed.ok()) << mixed.error().message;
  EXPECT_TRUE(mixed->items[0].rewards.empty());
  // Entries that name only defaults, or none at all, grade nothing.
  auto plain = parse("# actions: a,b\nx_p,correct_action,rewards\n1,a,;;\n1,a,a=1; b=-1\n");
  ASSERT_TRUE(plain.ok()) << plain.error().message;
  EXPECT_TRUE(plain->items[0].rewards.empty());
  EXPECT_TRUE(plain->items[1].rewards.empty());
  EXPECT_EQ(mixed->items[1].rewards, (std::vector<double>{0.25, 1.0, -0.5}));
}

TEST(StreamCsv, BadGradedRewardsAreNamed) {
  const std::string head = "# actions: a,b\nx_p,correct_action,rewards\n";
  expectError(head + "1,a,b=2\n", "test.csv:3: column 3 (rewards): the reward of b, '2', is not");
  expectError(head + "1,a,b\n", "'b' is not action=reward");
  expectError(head + "1,a,z=0.5\n", "unknown action 'z'");
  expectError(head + "1,a,b=1\n", "b is rewarded as well as the correct action a");
  expectError(head + "1,a,a=-0.5\n", "the correct action a is rewarded -0.5");
}

TEST(StreamCsv, SchemaComesFromTheHeader) {
  auto stream = parse(
      "correct_action,size_small,weight_light,size_big,weight_heavy\n"
      "keep,0.9,0.2,0.1,0.8\n"
      "drop,0.1,1,0.9,0\n");
  ASSERT_TRUE(stream.ok()) << stream.error().message;
  EXPECT_EQ(stream->schema.describe(), "size(small,big) weight(light,heavy)");
  EXPECT_EQ(stream->actions.names(), (std::vector<std::string>{"keep", "drop"}));
  ASSERT_EQ(stream->items.size(), 2u);
  EXPECT_EQ(stream->items[0].values, (std::vector<double>{0.9, 0.1, 0.2, 0.8}));
  EXPECT_EQ(stream->items[1].correct_action, 1u);
  EXPECT_TRUE(stream->items[0].type.empty());
}

TEST(StreamCsv, DeclaredActionsKeepUnusedOnes) {
  auto stream = parse("# actions: a,b,c\nx_p,x_q,correct_action\n1,0,b\n");
  ASSERT_TRUE(stream.ok());
  EXPECT_EQ(stream->actions.size(), 3u);
  EXPECT_EQ(stream->items[0].correct_action, 1u);
}

TEST(StreamCsv, ErrorsNameLineAndColumn) {
  expectError("x_p,x_q\n1,0\n", "missing column correct_action");
  expectError("x_p,x_q,correct_action\n1,zero,a\n", "test.csv:2: column 2 (x_q): 'zero'");
  expectError("x_p,x_q,correct_action\n1,0,a\n0.5,nan,a\n", "test.csv:3: column 2 (x_q) is NaN");
  expectError("x_p,x_q,correct_action\n1,1.5,a\n", "outside [0, 1]");
  expectError("x_p,x_q,correct_action\n1,0\n", "test.csv:2: has 2 fields");
  expectError("# actions: a,b\nx_p,x_q,correct_action\n1,0,c\n", "unknown action 'c'");
  expectError("x_p,x_p,correct_action\n", "appears twice");
  expectError("xp,correct_action\n", "neither type, correct_action");
  expectError("", "no header row");
  expectError("x_p,correct_action\n1,\n", "column 2 (correct_action)");
}

TEST(StreamCsv, ASpreadsheetsByteOrderMarkAndQuotesAreTakenOff) {
  auto stream = parse("\xEF\xBB\xBFx_p,x_q,correct_action\n\"0.25\",0.75,\"a\"\n");
  ASSERT_TRUE(stream.ok()) << stream.error().message;
  EXPECT_EQ(stream->items[0].values, (std::vector<double>{0.25, 0.75}));
  EXPECT_EQ(stream->actions.names(), (std::vector<std::string>{"a"}));
}

TEST(StreamCsv, ANulByteIsNamedAsSuch) {
  expectError(std::string("x_p,x_q,correct_action\n1,0\0,a\n", 30), "test.csv:2: holds a NUL byte");
  expectError(std::string("x_p\0,correct_action\n", 20), "test.csv:1: holds a NUL byte");
}

TEST(StreamCsv, MissingFileIsAnIoError) {
  auto stream = readStreamCsvFile("/nonexistent/stream.csv");
  ASSERT_FALSE(stream.ok());
  EXPECT_EQ(stream.error().code, ErrorCode::IoError);
}

}  // namespace
}  // namespace hybridcat::io
