#include "hybridcat/session/session.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "hybridcat/session/describe.h"
#include "hybridcat/session/feedback.h"

namespace hybridcat::session {
namespace {

using knowledge::Reward;

const std::vector<double> kRedApple = {1, 0, 0, 0, 1, 0};
const std::vector<double> kGreenBlock = {0, 1, 0, 0, 0, 1};

class SessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() /
        ("hybridcat_session_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    path_ = (dir_ / "kb.sqlite").string();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path dir_;
  std::string path_;
};

TEST_F(SessionTest, AStepIsCommittedBeforeItIsAcknowledged) {
  auto session = Session::create(path_, NewStore{}).value();
  const ActionId basket = session.actions().find("fruit-basket").value();
  auto pending = session.present(kRedApple, "test:1").value();
  EXPECT_EQ(pending.source, "test:1");
  EXPECT_TRUE(pending.decision.new_category);
  ASSERT_TRUE(session.pending().has_value());

  const auto episode = session.answer(feedbackFromCorrect(pending.decision, basket)).value();
  EXPECT_EQ(episode.id, 1);
  EXPECT_EQ(episode.correct_action, basket);
  EXPECT_FALSE(session.pending().has_value());
  EXPECT_EQ(session.store().episodeCount(), 1);

  // A reader beside the session sees the step, and the same learner; a second writer is
  // refused, naming this process.
  auto reader = io::KnowledgeStore::open(path_, io::StoreAccess::ReadOnly).value();
  EXPECT_EQ(reader.episodeCount(), 1);
  EXPECT_EQ(reader.learner().value().state(), session.learner().state());
  const auto second = Session::open(path_);
  ASSERT_FALSE(second.ok());
  EXPECT_NE(second.error().message.find("in use by process " + std::to_string(::getpid())),
            std::string::npos)
      << second.error().message;
}

TEST_F(SessionTest, OneObjectAtATimeAndDiscardRestoresTheStoredLearner) {
  auto session = Session::create(path_, NewStore{}).value();
  const auto before = session.learner().state();
  ASSERT_TRUE(session.present(kRedApple, "a").ok());
  const auto second = session.present(kGreenBlock, "b");
  ASSERT_FALSE(second.ok());
  EXPECT_NE(second.error().message.find("awaits its reward"), std::string::npos);
  ASSERT_TRUE(session.discard().ok());
  EXPECT_FALSE(session.pending().has_value());
  EXPECT_EQ(session.learner().state(), before);
  EXPECT_EQ(session.store().episodeCount(), 0);
  EXPECT_FALSE(session.answer({1.0, std::nullopt}).ok());
}

TEST_F(SessionTest, BadValuesAreRefusedAndChangeNothing) {
  auto session = Session::create(path_, NewStore{}).value();
  const auto before = session.learner().state();
  const auto refused = session.present(std::vector<double>{1, 0, 0}, "short");
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().code, ErrorCode::InvalidInput);
  EXPECT_FALSE(session.pending().has_value());
  EXPECT_EQ(session.learner().state(), before);
}

TEST_F(SessionTest, AnObjectWhoseRequestWasAnsweredIsRefusedBeforeItIsLearnt) {
  auto session = Session::create(path_, NewStore{}).value();
  ASSERT_TRUE(session.present(kRedApple, "robot", "req-1").ok());
  ASSERT_TRUE(session.answer({1.0, std::nullopt}).ok());
  const auto after = session.learner().state();
  const auto again = session.present(kRedApple, "robot", "req-1");
  ASSERT_FALSE(again.ok());
  EXPECT_EQ(again.error().code, ErrorCode::InvalidInput);
  EXPECT_NE(again.error().message.find("request 'req-1' was answered already (episode 1)"),
            std::string::npos)
      << again.error().message;
  EXPECT_FALSE(session.pending().has_value());
  EXPECT_EQ(session.learner().state(), after);
  EXPECT_TRUE(session.present(kRedApple, "robot", "req-2").ok());
}

TEST_F(SessionTest, UndoTakesBackTheLastStep) {
  auto session = Session::create(path_, NewStore{}).value();
  const auto fresh = session.learner().state();
  auto pending = session.present(kRedApple, "a").value();
  ASSERT_TRUE(session.answer({-1.0, std::nullopt}).ok());
  const auto after_one = session.learner().state();
  pending = session.present(kGreenBlock, "b").value();
  ASSERT_TRUE(session.answer({1.0, std::nullopt}).ok());
  EXPECT_EQ(session.undo().value(), 1);
  EXPECT_EQ(session.learner().state(), after_one);
  EXPECT_EQ(session.undo().value(), 0);
  EXPECT_EQ(session.learner().state(), fresh);
}

TEST_F(SessionTest, OpenOrCreateMakesTheStoreOnceAndRefusesNewOptionsForIt) {
  int made = 0;
  auto start = [&]() -> Result<NewStore> {
    ++made;
    return NewStore{};
  };
  bool created = false;
  ASSERT_TRUE(Session::openOrCreate(path_, start, true, &created).ok());
  EXPECT_TRUE(created);
  EXPECT_TRUE(Session::openOrCreate(path_, start, false, &created).ok());
  EXPECT_FALSE(created);
  EXPECT_EQ(made, 1);
  const auto refused = Session::openOrCreate(path_, start, true);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().code, ErrorCode::InvalidArgument);
  EXPECT_NE(refused.error().message.find("options are fixed"), std::string::npos);
}

TEST(Feedback, RewardWordsAndActionNames) {
  const ActionSet actions = ActionSet::sortingScenario();
  knowledge::Decision decision;
  decision.action = actions.find("fruit-basket").value();
  EXPECT_EQ(parseFeedback("+", decision, actions).value(), (Feedback{1.0, {}}));
  EXPECT_EQ(parseFeedback("bad", decision, actions).value(), (Feedback{-1.0, {}}));
  EXPECT_EQ(parseFeedback("0", decision, actions).value(), (Feedback{0.0, {}}));
  EXPECT_EQ(parseFeedback("fruit-basket", decision, actions).value(),
            (Feedback{1.0, decision.action}));
  const ActionId bin = actions.find("rubbish-bin").value();
  EXPECT_EQ(parseFeedback("rubbish-bin", decision, actions).value(), (Feedback{-1.0, bin}));
  // A graded reward: good, but not the best (D53).
  EXPECT_EQ(parseFeedback("0.5", decision, actions).value(), (Feedback{0.5, {}}));
  EXPECT_EQ(parseFeedback("-0.25", decision, actions).value(), (Feedback{-0.25, {}}));
  const auto unknown = parseFeedback("maybe", decision, actions);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("'maybe'"), std::string::npos);
  EXPECT_NE(unknown.error().message.find("a number in [-1, 1]"), std::string::npos);
  EXPECT_NE(unknown.error().message.find("rubbish-bin"), std::string::npos);
  const auto outside = parseFeedback("2", decision, actions);
  ASSERT_FALSE(outside.ok());
  EXPECT_NE(outside.error().message.find("'2' is outside [-1, 1]"), std::string::npos);
}

TEST(Describe, DecisionFeaturesAndEvents) {
  const ActionSet actions = ActionSet::sortingScenario();
  knowledge::Decision d;
  d.category = 3;
  d.action = 0;
  d.rule = knowledge::SelectionRule::Analogy;
  d.analogy = 1;
  d.analogy_similarity = 0.8126;
  EXPECT_EQ(explainDecision(d, actions), "category 3 -> " + actions.name(0) + " by " +
                                             std::string(toString(d.rule)) +
                                             " with category 1 (similarity 0.813)");
  EXPECT_EQ(describeFeatures(kRedApple, Schema::sortingScenario()),
            "color: red 1 green 0 yellow 0 brown 0; shape: circular 1 rectangular 0");
  knowledge::Event merged;
  merged.kind = knowledge::Event::Kind::Merged;
  merged.category = 2;
  merged.other = 5;
  EXPECT_EQ(describeEvents(std::vector<knowledge::Event>{merged}), "; merged 5 into 2");
  EXPECT_EQ(describeEvents({}), "");
  using Kind = knowledge::Event::Kind;
  const std::vector<knowledge::Event> restart{
      {Kind::Removed, 9, 1}, {Kind::Removed, 9, 2}, {Kind::WorldChanged, 9, 3, 3}};
  EXPECT_EQ(describeEvents(restart),
            "; the world changed: 2 categories removed, category 3 starts again");
  const std::vector<knowledge::Event> forget{{Kind::WorldChanged, 9, 3, 3}};
  EXPECT_EQ(describeEvents(forget), "; the world changed: experiences forgotten");
  EXPECT_EQ(describeEvents(std::vector<knowledge::Event>{{Kind::Removed, 4, 7}}), "; removed 7");
  // A faded category is said once, with the objects it held; its removal goes without saying.
  knowledge::Event faded{Kind::Faded, 40, 6};
  faded.amount = 2;
  EXPECT_EQ(describeEvents(std::vector<knowledge::Event>{merged, faded, {Kind::Removed, 40, 6}}),
            "; merged 5 into 2, faded: 6 unseen too long, forgotten with its 2 objects");
}

}  // namespace
}  // namespace hybridcat::session
