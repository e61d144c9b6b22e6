#include "hybridcat/server/supervisor_api.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>

#include "hybridcat/core/content_hash.h"
#include "hybridcat/eval/perception/training.h"
#include "hybridcat/io/labels_csv.h"
#include "hybridcat/vision/perception.h"

namespace hybridcat::server {
namespace {

using nlohmann::json;

class SupervisorApiTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("hybridcat_api_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    path_ = (dir_ / "kb.sqlite").string();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::unique_ptr<SupervisorApi> openApi(ApiOptions options = {}) {
    auto session = std::filesystem::exists(path_)
                       ? session::Session::open(path_)
                       : session::Session::create(path_, session::NewStore{});
    return SupervisorApi::create(
               std::move(session).value(), [] { return vision::Perception::withShippedModels(); },
               options)
        .value();
  }

  std::string fileBytes() const {
    std::ifstream in(path_, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
  }

  std::filesystem::path dir_;
  std::string path_;
};

const json kRedApple = {{"values", {1, 0, 0, 0, 1, 0}}, {"source", "test:red-apple"}};

TEST_F(SupervisorApiTest, ADecisionIsPendingUntilItsRewardIsStored) {
  auto api = openApi();
  const Reply shown = api->presentValues(kRedApple);
  ASSERT_EQ(shown.status, 201) << shown.body.dump();
  const std::string id = shown.body["id"];
  EXPECT_EQ(shown.body["source"], "test:red-apple");
  EXPECT_TRUE(shown.body["decision"]["new_category"].get<bool>());
  EXPECT_EQ(api->state().body["pending"]["id"], id);

  const Reply answered = api->reward(id, {{"correct_action", "fruit-basket"}});
  ASSERT_EQ(answered.status, 200) << answered.body.dump();
  EXPECT_EQ(answered.body["episode"]["id"], 1);
  EXPECT_TRUE(api->state().body["pending"].is_null());
  EXPECT_EQ(api->state().body["episodes"], 1);
  EXPECT_EQ(api->state().body["task"], io::kFirstTask);

  // Stored before the answer returned: a new session on the file sees it.
  api.reset();
  EXPECT_EQ(openApi()->state().body["episodes"], 1);
}

TEST_F(SupervisorApiTest, ARewardIsTakenOnceAndOnlyForThePendingDecision) {
  auto api = openApi();
  const std::string first = api->presentValues(kRedApple).body["id"];
  EXPECT_EQ(api->reward("not-an-id", {{"reward", "+"}}).status, 409);
  EXPECT_EQ(api->reward(first, {{"reward", "+"}}).status, 200);
  const Reply again = api->reward(first, {{"reward", "+"}});
  EXPECT_EQ(again.status, 409);
  EXPECT_NE(again.body["error"].get<std::string>().find(first), std::string::npos);

  // The next decision has another id, so a late answer to the first cannot land on it.
  const std::string second = api->presentValues(kRedApple).body["id"];
  EXPECT_NE(second, first);
  EXPECT_EQ(api->reward(first, {{"reward", "-"}}).status, 409);
  EXPECT_EQ(api->state().body["episodes"], 1);
}

// A graded reward, as a number or as text, is stored as given and kept in the estimate (D53).
TEST_F(SupervisorApiTest, AGradedRewardIsStoredAndLearntAsGiven) {
  auto api = openApi();
  Reply answered = api->reward(api->presentValues(kRedApple).body["id"], {{"reward", 0.5}});
  ASSERT_EQ(answered.status, 200) << answered.body.dump();
  EXPECT_EQ(answered.body["episode"]["reward"], "0.5");
  answered = api->reward(api->presentValues(kRedApple).body["id"], {{"reward", "0.25"}});
  ASSERT_EQ(answered.status, 200) << answered.body.dump();
  EXPECT_EQ(answered.body["episode"]["reward"], "0.25");
  api.reset();
  // The log replays to the knowledge the rewards built.
  auto store = io::KnowledgeStore::open(path_, io::StoreAccess::ReadOnly).value();
  const auto episodes = store.episodes().value();
  ASSERT_EQ(episodes.size(), 2u);
  EXPECT_EQ(episodes[0].reward, 0.5);
  EXPECT_EQ(episodes[1].reward, 0.25);
  auto replayed = knowledge::Learner::fromState(store.baseState()).value();
  ASSERT_TRUE(io::replayEpisodes(replayed, episodes).ok());
  const knowledge::LearnerState stored = store.currentState();
  EXPECT_EQ(replayed.state(), stored);
  const auto& category = stored.categories.front();
  const ActionId acted = episodes[0].performed;
  EXPECT_EQ(category.rewarded[acted], episodes[1].performed == acted ? 2u : 1u);
}

TEST_F(SupervisorApiTest, ARequestIdMakesShowingAnObjectExactlyOnce) {
  json object = kRedApple;
  object["request_id"] = "robot-7:object-1";
  std::string id;
  {
    auto api = openApi();
    const Reply shown = api->presentValues(object);
    ASSERT_EQ(shown.status, 201);
    id = shown.body["id"];
    // Sent again while pending: the same decision, not a second one.
    const Reply again = api->presentValues(object);
    EXPECT_EQ(again.status, 200);
    EXPECT_EQ(again.body["id"], id);
    ASSERT_EQ(api->reward(id, {{"reward", "+"}}).status, 200);
  }
  // Sent again after its answer, even by a restarted server: the stored episode.
  auto api = openApi();
  const Reply stored = api->presentValues(object);
  ASSERT_EQ(stored.status, 200) << stored.body.dump();
  EXPECT_TRUE(stored.body["already_stored"].get<bool>());
  EXPECT_EQ(stored.body["episode"]["id"], 1);
  EXPECT_EQ(stored.body["episode"]["request_id"], "robot-7:object-1");
  EXPECT_EQ(api->state().body["episodes"], 1);
  EXPECT_TRUE(api->state().body["pending"].is_null());
  object["request_id"] = std::string(200, 'x');
  EXPECT_EQ(api->presentValues(object).status, 400);
}

TEST_F(SupervisorApiTest, DecisionIdsDifferAcrossRestarts) {
  std::string before;
  {
    auto api = openApi();
    before = api->presentValues(kRedApple).body["id"];
  }
  auto api = openApi();
  const std::string after = api->presentValues(kRedApple).body["id"];
  EXPECT_NE(before, after);
  EXPECT_EQ(api->reward(before, {{"reward", "+"}}).status, 409);
}

TEST_F(SupervisorApiTest, ASecondObjectWaitsForTheAnswerToTheFirst) {
  auto api = openApi();
  const std::string id = api->presentValues(kRedApple).body["id"];
  const Reply refused = api->presentValues(kRedApple);
  EXPECT_EQ(refused.status, 409);
  EXPECT_NE(refused.body["error"].get<std::string>().find(id), std::string::npos);
  EXPECT_EQ(api->discard(id).status, 200);
  EXPECT_EQ(api->presentValues(kRedApple).status, 201);
}

TEST_F(SupervisorApiTest, BadBodiesAreRefusedWithTheirReasonAndChangeNothing) {
  auto api = openApi();
  ASSERT_EQ(api->reward(api->presentValues(kRedApple).body["id"], {{"reward", "+"}}).status, 200);
  const std::string stored = fileBytes();
  const std::vector<std::pair<json, std::string>> bad = {
      {json::array(), "JSON object"},
      {{{"values", {1, 0, 0}}}, "6"},
      {{{"values", {1, 0, 0, 0, "x", 0}}}, "non-number"},
      {{{"values", {2, 0, 0, 0, 1, 0}}}, ""},
      {{{"features", {{"color", {1, 0, 0, 0}}}}}, "shape"},
      {{{"features", {{"color", {1, 0, 0, 0}}, {"shape", {1, 0}}, {"size", {1}}}}}, "size"},
      {{{"nothing", 1}}, "values"},
  };
  for (const auto& [body, says] : bad) {
    const Reply reply = api->presentValues(body);
    EXPECT_EQ(reply.status, 400) << body.dump();
    EXPECT_NE(reply.body["error"].get<std::string>().find(says), std::string::npos)
        << body.dump() << " -> " << reply.body.dump();
  }
  const std::string id = api->presentValues(kRedApple).body["id"];
  EXPECT_EQ(api->reward(id, {{"reward", "maybe"}}).status, 400);
  const Reply outside = api->reward(id, {{"reward", 1.5}});
  EXPECT_EQ(outside.status, 400);
  EXPECT_NE(outside.body["error"].get<std::string>().find("outside [-1, 1]"), std::string::npos);
  EXPECT_EQ(api->reward(id, {{"reward", "-2"}}).status, 400);
  EXPECT_EQ(api->reward(id, {{"correct_action", "oven"}}).status, 400);
  EXPECT_EQ(api->reward(id, json::object()).status, 400);
  EXPECT_EQ(api->state().body["pending"]["id"], id);  // still awaiting a good answer
  ASSERT_EQ(api->discard(id).status, 200);
  EXPECT_EQ(fileBytes(), stored);
}

TEST_F(SupervisorApiTest, ObjectsCanBeGivenByFeatureName) {
  auto api = openApi();
  const Reply shown =
      api->presentValues({{"features", {{"shape", {0, 1}}, {"color", {0, 1, 0, 0}}}}});
  ASSERT_EQ(shown.status, 201) << shown.body.dump();
  EXPECT_EQ(shown.body["values"], json({0.0, 1.0, 0.0, 0.0, 0.0, 1.0}));
}

TEST_F(SupervisorApiTest, UndoTakesBackTheLastStepAndItsWeights) {
  auto api = openApi();
  EXPECT_EQ(api->undo().status, 409);
  for (const char* action : {"fruit-basket", "toy-box"}) {
    const std::string id = api->presentValues(kRedApple).body["id"];
    ASSERT_EQ(api->reward(id, {{"correct_action", action}}).status, 200);
  }
  EXPECT_EQ(api->history().body["weights"].size(), 2u);
  const Reply undone = api->undo();
  ASSERT_EQ(undone.status, 200);
  EXPECT_EQ(undone.body["episodes"], 1);
  const json history = api->history().body;
  EXPECT_EQ(history["episodes"].size(), 1u);
  ASSERT_EQ(history["weights"].size(), 1u);
  EXPECT_EQ(history["weights"][0]["episode"], 1);
}

TEST_F(SupervisorApiTest, TheWeightHistoryIsRebuiltFromTheLog) {
  json live;
  {
    auto api = openApi();
    for (int i = 0; i < 6; ++i) {
      const double round = i % 3 == 0 ? 1.0 : 0.0;
      const json object = {{"values", {i % 2, 1 - i % 2, 0, 0, round, 1 - round}}};
      const std::string id = api->presentValues(object).body["id"];
      ASSERT_EQ(api->reward(id, {{"reward", i % 2 ? "+" : "-"}}).status, 200);
    }
    live = api->history().body["weights"];
  }
  EXPECT_EQ(openApi()->history().body["weights"], live);
}

TEST_F(SupervisorApiTest, EveryChangeIsPublished) {
  auto api = openApi();
  const std::uint64_t start = api->events().latest();
  const std::string id = api->presentValues(kRedApple).body["id"];
  auto decision = api->events().waitAfter(start, std::chrono::milliseconds(0));
  ASSERT_TRUE(decision.has_value());
  EXPECT_EQ(json::parse(decision->data)["kind"], "decision");
  api->reward(id, {{"reward", "+"}});
  auto episode = api->events().waitAfter(decision->sequence, std::chrono::milliseconds(0));
  ASSERT_TRUE(episode.has_value());
  EXPECT_EQ(json::parse(episode->data)["kind"], "episode");
  EXPECT_EQ(json::parse(episode->data)["episodes"], 1);
  EXPECT_FALSE(api->events().waitAfter(episode->sequence, std::chrono::milliseconds(0)));
}

TEST_F(SupervisorApiTest, APictureIsPerceivedAndItsFiguresKept) {
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(200, 200, 200));
  cv::circle(image, {160, 120}, 50, cv::Scalar(30, 30, 200), cv::FILLED);
  std::vector<unsigned char> png;
  cv::imencode(".png", image, png);
  auto api = openApi();
  const Reply shown =
      api->presentEncodedImage(std::string(png.begin(), png.end()), "upload:apple.png");
  ASSERT_EQ(shown.status, 201) << shown.body.dump();
  EXPECT_GT(shown.body["percept"]["color"]["red"].get<double>(), 0.5);
  const std::string id = shown.body["id"];
  for (const char* figure : {"photo", "silhouette", "quarters", "shape"}) {
    auto figure_png = api->figurePng(id, figure);
    ASSERT_TRUE(figure_png.has_value()) << figure;
    EXPECT_FALSE(cv::imdecode(std::vector<unsigned char>(figure_png->begin(), figure_png->end()),
                              cv::IMREAD_COLOR)
                     .empty());
  }
  EXPECT_FALSE(api->figurePng(id, "../kb.sqlite").has_value());
  EXPECT_FALSE(api->figurePng("other", "photo").has_value());
  // The stored episode names the picture by its bytes as well as by the name it came with.
  const Reply answered = api->reward(id, {{"reward", "+"}});
  ASSERT_EQ(answered.status, 200) << answered.body.dump();
  EXPECT_EQ(answered.body["episode"]["source"],
            "upload:apple.png (" + contentHash(std::string(png.begin(), png.end())) + ")");
}

TEST_F(SupervisorApiTest, WhatIsNotAPictureIsRefused) {
  auto api = openApi();
  EXPECT_EQ(api->presentEncodedImage("", "upload:empty").status, 400);
  const Reply text = api->presentEncodedImage("just text, not a picture", "upload:notes.txt");
  EXPECT_EQ(text.status, 415);
  EXPECT_NE(text.body["error"].get<std::string>().find("notes.txt"), std::string::npos);
  EXPECT_EQ(api->state().body["episodes"], 0);
  EXPECT_TRUE(api->state().body["pending"].is_null());
}

TEST_F(SupervisorApiTest, TheGraphIsDrawnAndRedrawnWhenTheKnowledgeChanges) {
  auto api = openApi();
  const std::string empty = api->graphSvg().value();
  EXPECT_NE(empty.find("<svg"), std::string::npos);
  const std::string id = api->presentValues(kRedApple).body["id"];
  api->reward(id, {{"reward", "+"}});
  const std::string one = api->graphSvg().value();
  EXPECT_NE(one, empty);
  EXPECT_EQ(api->graphSvg().value(), one);
}

TEST_F(SupervisorApiTest, TheGraphShowsWhatFadedAndForgetsItOnUndo) {
  const std::string forgotten = "forgotten, unseen too long: 1 category";
  {
    auto api = openApi();
    // A red apple seen brownish once, then only red apples and yellow blocks: it fades (D52).
    const json odd = {{"values", {0.4, 0.05, 0.05, 0.5, 0.7, 0.3}}};
    std::string id = api->presentValues(odd).body["id"];
    ASSERT_EQ(api->reward(id, {{"correct_action", "fruit-basket"}}).status, 200);
    bool faded = false;
    for (int i = 0; i < 200 && !faded; ++i) {
      const bool apple = i % 2 == 0;
      const json object = apple ? kRedApple : json{{"values", {0, 0, 1, 0, 0, 1}}};
      id = api->presentValues(object).body["id"];
      const Reply answered =
          api->reward(id, {{"correct_action", apple ? "fruit-basket" : "toy-box"}});
      ASSERT_EQ(answered.status, 200);
      for (const json& event : answered.body["episode"]["events"]) {
        faded |= event["kind"] == "faded";
      }
    }
    ASSERT_TRUE(faded);
    EXPECT_NE(api->graphSvg().value().find(forgotten), std::string::npos);
  }
  // Rebuilt from the log by a new server; gone again once the step that faded it is undone.
  auto api = openApi();
  EXPECT_NE(api->graphSvg().value().find(forgotten), std::string::npos);
  ASSERT_EQ(api->undo().status, 200);
  EXPECT_EQ(api->graphSvg().value().find(forgotten), std::string::npos);
}

// A table of three objects apart on a grey cloth: a red ball, a green block, a yellow ball.
std::string threeObjectsPng() {
  cv::Mat image(240, 480, CV_8UC3, cv::Scalar(190, 190, 190));
  cv::circle(image, {80, 120}, 40, cv::Scalar(30, 30, 200), cv::FILLED);
  cv::rectangle(image, cv::Rect(195, 85, 90, 70), cv::Scalar(40, 160, 40), cv::FILLED);
  cv::circle(image, {400, 120}, 40, cv::Scalar(30, 210, 230), cv::FILLED);
  std::vector<unsigned char> png;
  cv::imencode(".png", image, png);
  return {png.begin(), png.end()};
}

TEST_F(SupervisorApiTest, EveryObjectOfAPictureIsShownInTurnLeftToRight) {
  ApiOptions options;
  options.all_objects = true;
  const std::string picture = threeObjectsPng();
  {
    auto api = openApi(options);
    const Reply first = api->presentEncodedImage(picture, "upload:table.png", "table-1");
    ASSERT_EQ(first.status, 201) << first.body.dump();
    EXPECT_EQ(first.body["scene"], (json{{"object", 1}, {"objects", 3}, {"waiting", 2}}));
    EXPECT_GT(first.body["percept"]["color"]["red"].get<double>(), 0.5);
    EXPECT_TRUE(api->figurePng(first.body["id"], "scene").has_value());
    EXPECT_NE(first.body["source"].get<std::string>().find("object 1 of 3"), std::string::npos);
    // Sent again meanwhile: the object of it now pending, not a second copy of the picture.
    EXPECT_EQ(api->presentEncodedImage(picture, "upload:table.png", "table-1").body["id"],
              first.body["id"]);
    // Answering one shows the next, further right.
    const Reply answered = api->reward(first.body["id"], {{"reward", "+"}});
    ASSERT_EQ(answered.status, 200) << answered.body.dump();
    const json second = answered.body["next"];
    EXPECT_EQ(second["scene"]["object"], 2);
    EXPECT_GT(second["percept"]["box"][0].get<int>(), first.body["percept"]["box"][0].get<int>());
    EXPECT_GT(second["percept"]["color"]["green"].get<double>(), 0.5);
    // Discarding one shows the next too; the last leaves nothing pending.
    const Reply skipped = api->discard(second["id"]);
    ASSERT_EQ(skipped.status, 200);
    const json third = skipped.body["next"];
    EXPECT_EQ(third["scene"], (json{{"object", 3}, {"objects", 3}, {"waiting", 0}}));
    const Reply last = api->reward(third["id"], {{"reward", "+"}});
    ASSERT_EQ(last.status, 200);
    EXPECT_FALSE(last.body.contains("next"));
    EXPECT_TRUE(api->state().body["pending"].is_null());
    EXPECT_EQ(api->state().body["episodes"], 2);
  }
  // After a restart the same picture shows only what is not stored: the discarded object.
  auto api = openApi(options);
  const Reply again = api->presentEncodedImage(picture, "upload:table.png", "table-1");
  ASSERT_EQ(again.status, 201) << again.body.dump();
  EXPECT_EQ(again.body["scene"]["object"], 2);
  EXPECT_EQ(again.body["scene"]["waiting"], 0);
  ASSERT_EQ(api->reward(again.body["id"], {{"reward", "-"}}).status, 200);
  const Reply stored = api->presentEncodedImage(picture, "upload:table.png", "table-1");
  EXPECT_EQ(stored.status, 200);
  EXPECT_EQ(stored.body["already_stored"], true);
  EXPECT_EQ(stored.body["episodes"].size(), 3u);
  EXPECT_EQ(api->state().body["episodes"], 3);
}

TEST_F(SupervisorApiTest, AnOutlineOfSeveralObjectsIsReportedWithTheDecision) {
  // Two touching red balls, with every split switched off: one region, far from convex.
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(190, 190, 190));
  cv::circle(image, {120, 120}, 40, cv::Scalar(30, 30, 200), cv::FILLED);
  cv::circle(image, {196, 120}, 40, cv::Scalar(30, 30, 200), cv::FILLED);
  std::vector<unsigned char> png;
  cv::imencode(".png", image, png);
  vision::PerceptionOptions never_split;
  never_split.segmentation.split_ratio = 0.01;
  never_split.segmentation.color_split = 0.0;
  never_split.segmentation.concavity_split = 0.0;
  ApiOptions options;
  options.all_objects = true;
  auto api =
      SupervisorApi::create(
          session::Session::create(path_, session::NewStore{}).value(),
          [never_split] { return vision::Perception::withShippedModels(never_split); }, options)
          .value();
  const Reply shown = api->presentEncodedImage(std::string(png.begin(), png.end()), "two.png");
  ASSERT_EQ(shown.status, 201) << shown.body.dump();
  EXPECT_EQ(shown.body["scene"]["objects"], 1);
  ASSERT_EQ(shown.body["percept"]["warnings"].size(), 1u);
  EXPECT_NE(shown.body["percept"]["warnings"][0].get<std::string>().find("several"),
            std::string::npos);
}

TEST_F(SupervisorApiTest, UndoDropsTheObjectsOfAPictureStillWaiting) {
  ApiOptions options;
  options.all_objects = true;
  auto api = openApi(options);
  const Reply first = api->presentEncodedImage(threeObjectsPng(), "upload:table.png");
  ASSERT_EQ(first.status, 201);
  const Reply answered = api->reward(first.body["id"], {{"reward", "+"}});
  ASSERT_EQ(answered.body["next"]["scene"]["object"], 2);
  ASSERT_EQ(api->undo().status, 200);
  EXPECT_TRUE(api->state().body["pending"].is_null());
  EXPECT_EQ(api->state().body["episodes"], 0);
  // A picture given after it starts afresh.
  EXPECT_EQ(api->presentEncodedImage(threeObjectsPng(), "upload:again.png").body["scene"]["object"],
            1);
}

TEST_F(SupervisorApiTest, AColorMarkedWrongIsKeptForTheNextAdaptation) {
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(200, 200, 200));
  cv::circle(image, {160, 120}, 50, cv::Scalar(30, 30, 200), cv::FILLED);
  std::vector<unsigned char> png;
  cv::imencode(".png", image, png);
  const std::string picture(png.begin(), png.end());
  {
    auto api = openApi();  // without --corrections
    const std::string id = api->presentEncodedImage(picture, "upload:apple.png").body["id"];
    EXPECT_EQ(api->correctColor(id, {{"color", "brown"}}).status, 404);
  }
  std::filesystem::remove(path_);
  ApiOptions options;
  options.corrections = (dir_ / "kept" / "corrections.csv").string();
  auto api = openApi(options);
  const Reply shown = api->presentEncodedImage(picture, "upload:apple.png");
  ASSERT_EQ(shown.status, 201);
  const std::string id = shown.body["id"];
  EXPECT_EQ(shown.body["colors"], (json{"red", "green", "yellow", "brown"}));
  EXPECT_EQ(api->correctColor("other", {{"color", "brown"}}).status, 409);
  EXPECT_EQ(api->correctColor(id, {{"colour", "brown"}}).status, 400);
  const Reply nameless = api->correctColor(id, {{"color", "light blue"}});
  EXPECT_EQ(nameless.status, 400);
  EXPECT_NE(nameless.body["error"].get<std::string>().find("'light blue' cannot name a color"),
            std::string::npos);

  const Reply kept = api->correctColor(id, {{"color", "brown"}});
  ASSERT_EQ(kept.status, 200) << kept.body.dump();
  const std::string cut_out = kept.body["picture"];
  EXPECT_FALSE(cv::imread(cut_out).empty());
  EXPECT_EQ(api->state().body["pending"]["corrected_color"], "brown");
  // A second correction of the same object changes its row; it is never kept twice.
  EXPECT_EQ(kept.body["new"], false);
  // A color the models do not know is kept as such, for the adaptation to add (P15).
  const Reply orange = api->correctColor(id, {{"color", "orange"}});
  ASSERT_EQ(orange.status, 200) << orange.body.dump();
  EXPECT_EQ(orange.body["new"], true);
  EXPECT_EQ(io::readLabelsCsv(options.corrections).value().at(0).color, "orange");
  ASSERT_EQ(api->correctColor(id, {{"color", "yellow"}}).status, 200);
  auto rows = io::readLabelsCsv(options.corrections).value();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].color, "yellow");
  EXPECT_EQ(rows[0].shape, "circular");
  EXPECT_EQ(std::filesystem::path(rows[0].file).filename(),
            std::filesystem::path(cut_out).filename());
  // The decision is still the person's to answer; an object given as values has no picture.
  ASSERT_EQ(api->reward(id, {{"reward", "+"}}).status, 200);
  EXPECT_EQ(api->correctColor(id, {{"color", "red"}}).status, 409);
  const std::string typed = api->presentValues(kRedApple).body["id"];
  EXPECT_EQ(api->correctColor(typed, {{"color", "red"}}).status, 409);
  EXPECT_EQ(io::readLabelsCsv(options.corrections).value().size(), 1u);
}

// A blue block on a grey table: none of the four colors.
std::string blueBlockPng(int k) {
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(190, 190, 190));
  image(cv::Rect(90 + 4 * k, 70 + 3 * k, 120, 80)).setTo(cv::Scalar(200, 60 + 6 * k, 30));
  std::vector<unsigned char> png;
  cv::imencode(".png", image, png);
  return {png.begin(), png.end()};
}

TEST_F(SupervisorApiTest, AColorNamedInThePageIsKnownFromTheNextPicture) {
  ApiOptions options;
  options.corrections = (dir_ / "kept" / "corrections.csv").string();
  const std::filesystem::path models = dir_ / "models";
  std::size_t adaptations = 0;
  // As serve --adapt-into does: the shipped models adapted to every kept correction.
  options.adapt = [&]() -> Result<AdaptedPerception> {
    ++adaptations;
    auto shipped = vision::Perception::withShippedModels().value();
    eval::perception::PerceptionTrainingOptions training;
    training.photos = io::readLabelsCsv(options.corrections).value();
    auto adapted = eval::perception::adaptPerceptionModels(shipped.channels()[0].classifier,
                                                           shipped.channels()[1].classifier,
                                                           training.photos, training);
    if (!adapted) return adapted.error();
    std::filesystem::create_directories(models);
    EXPECT_TRUE(adapted->color.save((models / vision::kColorModelFile).string()).ok());
    EXPECT_TRUE(adapted->shape.save((models / vision::kShapeModelFile).string()).ok());
    return AdaptedPerception{
        [models] { return vision::Perception::fromModelDirectory(models.string()); },
        adapted->photos, adapted->new_colors};
  };
  auto api = openApi(options);
  const Reply first = api->presentEncodedImage(blueBlockPng(0), "upload:blue_0.png");
  ASSERT_EQ(first.status, 201) << first.body.dump();
  const std::string id = first.body["id"];
  ASSERT_EQ(api->correctColor(id, {{"color", "blue"}}).status, 200);
  const Reply answered = api->reward(id, {{"reward", "+"}});
  ASSERT_EQ(answered.status, 200) << answered.body.dump();
  EXPECT_EQ(adaptations, 1u);
  EXPECT_EQ(answered.body["adapted"]["new_colors"], (json{"blue"})) << answered.body.dump();
  EXPECT_EQ(answered.body["adapted"]["pictures"], 1);
  EXPECT_EQ(api->state().body["features"][0]["characteristics"],
            (json{"red", "green", "yellow", "brown", "blue"}));

  // The next blue block is blue to the learner; an answer without a correction adapts nothing.
  const Reply second = api->presentEncodedImage(blueBlockPng(1), "upload:blue_1.png");
  ASSERT_EQ(second.status, 201) << second.body.dump();
  const std::string next = second.body["id"];
  EXPECT_EQ(second.body["colors"], (json{"red", "green", "yellow", "brown", "blue"}));
  const Reply stored = api->reward(next, {{"reward", "+"}});
  ASSERT_EQ(stored.status, 200) << stored.body.dump();
  EXPECT_FALSE(stored.body.contains("adapted"));
  EXPECT_EQ(adaptations, 1u);
  const auto episodes =
      io::KnowledgeStore::open(path_, io::StoreAccess::ReadOnly).value().episodes().value();
  ASSERT_EQ(episodes.size(), 2u);
  EXPECT_EQ(episodes[0].features.size(), 7u);
  EXPECT_EQ(episodes[0].features[4], 0.0);  // perceived before blue was a color
  EXPECT_EQ(episodes[1].features[4], 1.0);
}

}  // namespace
}  // namespace hybridcat::server
