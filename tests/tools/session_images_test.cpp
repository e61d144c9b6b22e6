// The supervisor session with pictures as objects: image files on the command line or typed at
// the prompt, and a watched folder. Each picture goes through the shipped perception.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <thread>

#include "cli_process.h"
#include "hybridcat/core/content_hash.h"
#include "hybridcat/io/knowledge_store.h"
#include "hybridcat/io/labels_csv.h"
#include "hybridcat/render/dataset.h"
#include "hybridcat/vision/perception.h"

namespace {

using namespace hybridcat;

// What the episode log names a picture by: its path and the content hash of its bytes.
std::string pictureSource(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
  return path.string() + " (" + contentHash(bytes) + ")";
}
namespace fs = std::filesystem;

using hybridcat::test_support::runShell;

fs::path scratch(const std::string& name) {
  return hybridcat::test_support::scratchDirectory("hybridcat_session_images_", name);
}

// Scene i of the held-out set, written as a PNG (kinds cycle apple, ball, block, box).
fs::path writeScene(const fs::path& dir, std::size_t i) {
  render::SceneOptions options;
  options.width = 320;
  options.height = 240;
  const auto scene = render::renderScene(render::datasetScene(render::kHeldOutSeed, i, options));
  const fs::path path = dir / ("object_" + std::to_string(i) + ".png");
  cv::imwrite(path.string(), scene.image);
  return path;
}

TEST(SessionImages, FilesAreStoredWithThePerceivedFeatures) {
  const auto dir = scratch("files");
  const fs::path apple = writeScene(dir, 0);
  const fs::path box = writeScene(dir, 3);
  std::ofstream(dir / "rewards.txt") << "fruit-basket\ntoy-box\n";
  const std::string kb = (dir / "kb.db").string();
  ASSERT_EQ(runShell(std::string(HYBRIDCAT_CLI) + " session --quiet --kb " + kb + " --rewards " +
                     (dir / "rewards.txt").string() + " " + apple.string() + " " + box.string() +
                     " < /dev/null > " + (dir / "out.txt").string() + " 2>&1"),
            0);
  auto store = io::KnowledgeStore::open(kb);
  ASSERT_TRUE(store.ok()) << store.error().message;
  auto episodes = store->episodes();
  ASSERT_TRUE(episodes.ok());
  ASSERT_EQ(episodes->size(), 2u);
  EXPECT_EQ((*episodes)[0].source, pictureSource(apple));
  EXPECT_NE((*episodes)[0].source, (*episodes)[1].source);
  // The stored features are what perception sees in the file.
  auto perception = vision::Perception::withShippedModels();
  ASSERT_TRUE(perception.ok());
  auto seen = perception->perceive(cv::imread(apple.string()));
  ASSERT_TRUE(seen.ok());
  EXPECT_EQ((*episodes)[0].features, seen->featureValues());
  EXPECT_EQ((*episodes)[1].correct_action, store->learner()->actions().find("toy-box"));
}

TEST(SessionImages, ACorrectedColorIsKeptForTheNextAdaptation) {
  const auto dir = scratch("corrections");
  const fs::path apple = writeScene(dir, 0);
  const fs::path box = writeScene(dir, 3);
  // The apple is said to be brown before its reward; the box is only rewarded.
  std::ofstream(dir / "rewards.txt") << "color brown\n+\n-\n";
  const std::string kb = (dir / "kb.db").string();
  const fs::path labels = dir / "site" / "corrections.csv";
  const std::string session = std::string(HYBRIDCAT_CLI) + " session --quiet --kb " + kb +
                              " --corrections " + labels.string() + " --rewards " +
                              (dir / "rewards.txt").string() + " ";
  ASSERT_EQ(runShell(session + apple.string() + " " + box.string() + " < /dev/null > " +
                     (dir / "out.txt").string() + " 2>&1"),
            0);
  std::ifstream file(labels);
  std::string header;
  std::string row;
  std::getline(file, header);
  std::getline(file, row);
  EXPECT_EQ(header, "file,color,shape");
  EXPECT_EQ(row, "corrected_1.png,brown,circular");
  EXPECT_FALSE(std::getline(file, row));  // the box was not corrected
  const cv::Mat cut = cv::imread((dir / "site" / "corrected_1.png").string());
  ASSERT_FALSE(cut.empty());
  EXPECT_LT(cut.cols, 320);  // the object with a margin, not the whole picture
  auto store = io::KnowledgeStore::open(kb, io::StoreAccess::ReadOnly);
  ASSERT_TRUE(store.ok());
  EXPECT_EQ(store->episodes()->size(), 2u);
  // The kept pictures are what train --adapt takes.
  EXPECT_EQ(runShell(std::string(HYBRIDCAT_CLI) + " train --adapt --photos " + labels.string() +
                     " -o " + (dir / "adapted").string() + " > /dev/null 2>&1"),
            0);
  EXPECT_TRUE(fs::exists(dir / "adapted" / "color_mlp.yml"));

  // A name no schema can take is refused, and that object's step is not stored.
  std::ofstream(dir / "bad.txt") << "color unknown\n+\n";
  const std::string bad = std::string(HYBRIDCAT_CLI) + " session --quiet --kb " + kb +
                          " --corrections " + labels.string() + " --rewards " +
                          (dir / "bad.txt").string() + " " + apple.string() + " < /dev/null > " +
                          (dir / "bad_out.txt").string() + " 2>&1";
  EXPECT_EQ(runShell(bad), 3);
  EXPECT_EQ(io::KnowledgeStore::open(kb, io::StoreAccess::ReadOnly)->episodes()->size(), 2u);
  std::ifstream said(dir / "bad_out.txt");
  const std::string message{std::istreambuf_iterator<char>(said), std::istreambuf_iterator<char>()};
  EXPECT_NE(message.find("'unknown' cannot name a color"), std::string::npos) << message;
}

TEST(SessionImages, AColorAPersonNamesBecomesAClassAndTheStoreWidensToIt) {
  const auto dir = scratch("named");
  // Blue blocks on a grey table: none of the four colors.
  auto blueBlock = [&](int k) {
    cv::Mat image(240, 320, CV_8UC3, cv::Scalar(190, 190, 190));
    image(cv::Rect(90 + 4 * k, 70 + 3 * k, 120, 80)).setTo(cv::Scalar(200, 60 + 6 * k, 30));
    const fs::path path = dir / ("blue_" + std::to_string(k) + ".png");
    cv::imwrite(path.string(), image);
    return path;
  };
  const fs::path apple = writeScene(dir, 0);
  const std::string kb = (dir / "kb.db").string();
  const fs::path labels = dir / "site" / "corrections.csv";
  std::ofstream(dir / "rewards.txt") << "+\ncolor blue\n+\ncolor blue\n+\n";
  const std::string cli = HYBRIDCAT_CLI;
  ASSERT_EQ(runShell(cli + " session --kb " + kb + " --corrections " + labels.string() +
                     " --rewards " + (dir / "rewards.txt").string() + " " + apple.string() + " " +
                     blueBlock(0).string() + " " + blueBlock(1).string() + " < /dev/null > " +
                     (dir / "out.txt").string() + " 2> " + (dir / "err.txt").string()),
            0);
  std::ifstream err_file(dir / "err.txt");
  const std::string said{std::istreambuf_iterator<char>(err_file),
                         std::istreambuf_iterator<char>()};
  EXPECT_NE(said.find("which adds blue as a color"), std::string::npos) << said;
  EXPECT_EQ(io::readLabelsCsv(labels.string()).value().size(), 2u);

  // The adaptation makes blue a class of its own...
  ASSERT_EQ(runShell(cli + " train --adapt --photos " + labels.string() + " -o " +
                     (dir / "models").string() + " > " + (dir / "adapt.txt").string() + " 2>&1"),
            0);
  std::ifstream adapt_file(dir / "adapt.txt");
  const std::string adapted{std::istreambuf_iterator<char>(adapt_file),
                            std::istreambuf_iterator<char>()};
  EXPECT_NE(adapted.find("new color: blue"), std::string::npos) << adapted;
  auto perception = vision::Perception::fromModelDirectory((dir / "models").string());
  ASSERT_TRUE(perception.ok()) << perception.error().message;
  EXPECT_EQ(perception->schema().describe(),
            "color(red,green,yellow,brown,blue) shape(circular,rectangular)");
  const auto other_blue = perception->perceive(cv::imread(blueBlock(2).string())).value();
  EXPECT_EQ(other_blue.percentages[0], (std::vector<double>{0, 0, 0, 0, 1}));
  EXPECT_FALSE(other_blue.unknown[0]);

  // ...and the store, opened with those models, widens to it without changing what it learnt.
  const auto before = io::KnowledgeStore::open(kb, io::StoreAccess::ReadOnly).value();
  const auto old_decisions = before.episodes().value();
  std::ofstream(dir / "more.txt") << "+\n";
  ASSERT_EQ(runShell(cli + " session --kb " + kb + " --models " + (dir / "models").string() +
                     " --rewards " + (dir / "more.txt").string() + " " + blueBlock(2).string() +
                     " < /dev/null > /dev/null 2> " + (dir / "err2.txt").string()),
            0);
  std::ifstream err2_file(dir / "err2.txt");
  const std::string widened{std::istreambuf_iterator<char>(err2_file),
                            std::istreambuf_iterator<char>()};
  EXPECT_NE(widened.find("widened from color(red,green,yellow,brown)"), std::string::npos)
      << widened;
  auto store = io::KnowledgeStore::open(kb, io::StoreAccess::ReadOnly).value();
  EXPECT_EQ(store.initialState().schema, perception->schema());
  const auto episodes = store.episodes().value();
  ASSERT_EQ(episodes.size(), 4u);
  for (std::size_t i = 0; i < old_decisions.size(); ++i) {
    EXPECT_EQ(episodes[i].decision, old_decisions[i].decision);
    EXPECT_EQ(episodes[i].features.size(), 7u);
    EXPECT_EQ(episodes[i].features[4], 0.0);
  }
  EXPECT_EQ(episodes[3].features[4], 1.0);  // the new picture is blue, to the learner too
}

TEST(SessionImages, AColorNamedInARunningSessionIsKnownFromTheNextPicture) {
  const auto dir = scratch("named_live");
  auto blueBlock = [&](int k) {
    cv::Mat image(240, 320, CV_8UC3, cv::Scalar(190, 190, 190));
    image(cv::Rect(90 + 4 * k, 70 + 3 * k, 120, 80)).setTo(cv::Scalar(200, 60 + 6 * k, 30));
    const fs::path path = dir / ("blue_" + std::to_string(k) + ".png");
    cv::imwrite(path.string(), image);
    return path;
  };
  const fs::path apple = writeScene(dir, 0);
  const std::string kb = (dir / "kb.db").string();
  const fs::path labels = dir / "site" / "corrections.csv";
  const fs::path models = dir / "models";
  // The first blue block is named blue; the second is perceived after the adaptation, and the
  // values typed after the pictures are read with blue among the colors.
  std::ofstream(dir / "rewards.txt") << "+\ncolor blue\n+\n+\n+\n";
  std::ofstream(dir / "typed.txt") << "0,0,0,0,1,0,1\n";
  const std::string cli = HYBRIDCAT_CLI;
  ASSERT_EQ(
      runShell(cli + " session --kb " + kb + " --corrections " + labels.string() +
               " --adapt-into " + models.string() + " --rewards " + (dir / "rewards.txt").string() +
               " " + apple.string() + " " + blueBlock(0).string() + " " + blueBlock(1).string() +
               " < " + (dir / "typed.txt").string() + " > " + (dir / "out.txt").string() + " 2> " +
               (dir / "err.txt").string()),
      0);
  std::ifstream err_file(dir / "err.txt");
  const std::string said{std::istreambuf_iterator<char>(err_file),
                         std::istreambuf_iterator<char>()};
  EXPECT_NE(said.find("adapted the models to 1 picture of"), std::string::npos) << said;
  EXPECT_NE(said.find("blue is a color of the models now"), std::string::npos) << said;
  EXPECT_NE(said.find("widened from color(red,green,yellow,brown)"), std::string::npos) << said;

  // The models written are those train --adapt makes of the same pictures.
  ASSERT_EQ(runShell(cli + " train --adapt --photos " + labels.string() + " -o " +
                     (dir / "offline").string() + " > /dev/null 2>&1"),
            0);
  for (const char* file : {vision::kColorModelFile, vision::kShapeModelFile}) {
    std::ifstream live(models / file), offline(dir / "offline" / file);
    const std::string a{std::istreambuf_iterator<char>(live), std::istreambuf_iterator<char>()};
    const std::string b{std::istreambuf_iterator<char>(offline), std::istreambuf_iterator<char>()};
    EXPECT_FALSE(a.empty()) << file;
    EXPECT_EQ(a, b) << file;
  }

  // The store took blue in the session: the episodes before it have 0 of it, the next blue
  // block is blue to the learner, and the learner replays to the stored state.
  auto store = io::KnowledgeStore::open(kb, io::StoreAccess::ReadOnly).value();
  EXPECT_EQ(store.currentState().schema.describe(),
            "color(red,green,yellow,brown,blue) shape(circular,rectangular)");
  const auto episodes = store.episodes().value();
  ASSERT_EQ(episodes.size(), 4u);
  EXPECT_EQ(episodes[0].features.size(), 7u);
  EXPECT_EQ(episodes[1].features[4], 0.0);  // perceived before the adaptation
  EXPECT_EQ(episodes[2].features[4], 1.0);
  EXPECT_EQ(episodes[3].source, "stdin:1");
  EXPECT_EQ(episodes[3].features, (std::vector<double>{0, 0, 0, 0, 1, 0, 1}));
  auto replayed = knowledge::Learner::fromState(store.initialState()).value();
  ASSERT_TRUE(io::replayEpisodes(replayed, episodes).ok());
  EXPECT_EQ(replayed.state(), store.currentState());

  // A later session with the same flags perceives with the adapted models from its first
  // picture, and adapts again from the shipped models, so that no picture counts twice.
  std::ofstream(dir / "more.txt") << "color blue\n+\n";
  ASSERT_EQ(runShell(cli + " session --kb " + kb + " --corrections " + labels.string() +
                     " --adapt-into " + models.string() + " --rewards " +
                     (dir / "more.txt").string() + " " + blueBlock(2).string() +
                     " < /dev/null > /dev/null 2> " + (dir / "err2.txt").string()),
            0);
  const auto later = io::KnowledgeStore::open(kb, io::StoreAccess::ReadOnly).value().episodes();
  ASSERT_EQ(later.value().size(), 5u);
  EXPECT_EQ(later.value()[4].features[4], 1.0);
  ASSERT_EQ(runShell(cli + " train --adapt --photos " + labels.string() + " -o " +
                     (dir / "offline2").string() + " > /dev/null 2>&1"),
            0);
  std::ifstream live(models / vision::kColorModelFile),
      offline(dir / "offline2" / vision::kColorModelFile);
  const std::string a{std::istreambuf_iterator<char>(live), std::istreambuf_iterator<char>()};
  const std::string b{std::istreambuf_iterator<char>(offline), std::istreambuf_iterator<char>()};
  EXPECT_EQ(io::readLabelsCsv(labels.string()).value().size(), 2u);
  EXPECT_EQ(a, b);

  // The models it adapts from cannot be where it writes.
  EXPECT_EQ(runShell(cli + " session --kb " + kb + " --corrections " + labels.string() +
                     " --models " + models.string() + " --adapt-into " + models.string() +
                     " --rewards " + (dir / "more.txt").string() + " " + blueBlock(3).string() +
                     " < /dev/null > /dev/null 2> " + (dir / "err3.txt").string()),
            2);
  EXPECT_EQ(io::KnowledgeStore::open(kb, io::StoreAccess::ReadOnly).value().episodeCount(), 5);
}

TEST(SessionImages, UnknownColorsAsAValueGiveTheStoreTheirCharacteristic) {
  const auto dir = scratch("unknown");
  // A blue block on a grey table: none of the four colors.
  cv::Mat blue(240, 320, CV_8UC3, cv::Scalar(190, 190, 190));
  blue(cv::Rect(100, 80, 120, 80)).setTo(cv::Scalar(200, 60, 30));
  const fs::path picture = dir / "blue.png";
  cv::imwrite(picture.string(), blue);
  const fs::path apple = writeScene(dir, 0);
  std::ofstream(dir / "rewards.txt") << "rubbish-bin\nfruit-basket\n";
  const std::string kb = (dir / "kb.db").string();
  const std::string session = std::string(HYBRIDCAT_CLI) + " session --quiet --kb " + kb;
  ASSERT_EQ(runShell(session + " --unknown-as-value --rewards " + (dir / "rewards.txt").string() +
                     " " + picture.string() + " " + apple.string() + " < /dev/null > " +
                     (dir / "out.txt").string() + " 2>&1"),
            0);
  {
    auto store = io::KnowledgeStore::open(kb, io::StoreAccess::ReadOnly);
    ASSERT_TRUE(store.ok()) << store.error().message;
    const knowledge::LearnerState state = store->currentState();
    const auto& colors = state.schema.feature(0).characteristics;
    ASSERT_EQ(colors.size(), 5u);
    EXPECT_EQ(colors.back(), vision::kUnknownValue);
    auto episodes = store->episodes();
    ASSERT_TRUE(episodes.ok());
    ASSERT_EQ(episodes->size(), 2u);
    EXPECT_EQ((*episodes)[0].features[4], 1.0);  // the blue block: unknown
    EXPECT_EQ((*episodes)[1].features[4], 0.0);  // the apple: a known color
    // The blue block and the red apple are two categories: nothing of red is in the unknown one.
    EXPECT_NE((*episodes)[0].decision.category, (*episodes)[1].decision.category);
  }
  // Without the flag, perception's schema is not the store's: refused with both named.
  const int rc = runShell(session + " " + picture.string() + " < /dev/null > /dev/null 2> " +
                          (dir / "err.txt").string());
  EXPECT_EQ(rc, 3);
  std::ifstream err(dir / "err.txt");
  const std::string message((std::istreambuf_iterator<char>(err)), {});
  EXPECT_NE(message.find("unknown"), std::string::npos) << message;
}

TEST(SessionImages, APictureWithoutAnObjectIsRefusedAndStoresNothing) {
  const auto dir = scratch("blank");
  cv::imwrite((dir / "blank.png").string(), cv::Mat(240, 320, CV_8UC3, cv::Scalar(90, 90, 90)));
  const fs::path apple = writeScene(dir, 0);
  const std::string kb = (dir / "kb.db").string();
  // One stored episode first, then a blank picture typed at the prompt.
  std::ofstream(dir / "input.txt") << apple.string() << "\n+\n"
                                   << (dir / "blank.png").string() << "\n+\n";
  const int rc =
      runShell(std::string(HYBRIDCAT_CLI) + " session --quiet --kb " + kb + " < " +
               (dir / "input.txt").string() + " > /dev/null 2> " + (dir / "err.txt").string());
  EXPECT_EQ(rc, 3);
  std::ifstream err(dir / "err.txt");
  const std::string message((std::istreambuf_iterator<char>(err)), {});
  EXPECT_NE(message.find("blank.png"), std::string::npos) << message;
  EXPECT_NE(message.find("no object"), std::string::npos) << message;
  auto store = io::KnowledgeStore::open(kb);
  ASSERT_TRUE(store.ok());
  EXPECT_EQ(store->episodeCount(), 1);
}

TEST(SessionImages, WatchedFolderTakesNewPicturesOnly) {
  const auto dir = scratch("watch");
  const fs::path folder = dir / "inbox";
  fs::create_directories(folder);
  writeScene(folder, 1);  // already there: not an object
  std::ofstream(dir / "rewards.txt") << "+\n-\n";
  const std::string kb = (dir / "kb.db").string();
  // `timeout` keeps a broken watcher from hanging the suite.
  const std::string command = "timeout 60 " + std::string(HYBRIDCAT_CLI) + " session --kb " + kb +
                              " --watch " + folder.string() + " --poll 0.05 --max-objects 2" +
                              " --rewards " + (dir / "rewards.txt").string() + " > " +
                              (dir / "out.txt").string() + " 2>&1";
  std::thread session([&] { EXPECT_EQ(runShell(command), 0); });
  // The session says when it has listed the folder's old files; only then are new ones new.
  for (int waited = 0; waited < 600; ++waited) {
    std::ifstream out(dir / "out.txt");
    const std::string text((std::istreambuf_iterator<char>(out)), {});
    if (text.find("watching") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  // Written elsewhere and renamed in, as cameras and copy tools do.
  const fs::path first = writeScene(dir, 4);
  fs::rename(first, folder / "a.png");
  const fs::path second = writeScene(dir, 7);
  fs::rename(second, folder / "b.png");
  session.join();
  auto store = io::KnowledgeStore::open(kb);
  ASSERT_TRUE(store.ok()) << store.error().message;
  auto episodes = store->episodes();
  ASSERT_TRUE(episodes.ok());
  ASSERT_EQ(episodes->size(), 2u);
  EXPECT_EQ((*episodes)[0].source, pictureSource(folder / "a.png"));
  EXPECT_EQ((*episodes)[1].source, pictureSource(folder / "b.png"));
}

}  // namespace
