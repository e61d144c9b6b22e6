// Several objects in one frame as a person meets them: render --max-objects, classify and
// session --all-objects, and scene-eval.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>
#include <string>

#include "cli_process.h"
#include "hybridcat/io/knowledge_store.h"

namespace {

namespace fs = std::filesystem;
using Output = hybridcat::test_support::CliOutput;

Output run(const std::string& arguments) { return hybridcat::test_support::runCli(arguments); }

fs::path scratch(const std::string& name) {
  return hybridcat::test_support::scratchDirectory("hybridcat_scene_cli_", name);
}

// A grey table with a red ball, a green block and a yellow ball, apart, left to right.
fs::path writeThreeObjects(const fs::path& dir) {
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(160, 160, 160));
  cv::rectangle(image, {20, 60}, {80, 110}, cv::Scalar(40, 160, 60), cv::FILLED);
  cv::circle(image, {150, 170}, 28, cv::Scalar(40, 190, 210), cv::FILLED);
  cv::circle(image, {250, 110}, 32, cv::Scalar(40, 40, 200), cv::FILLED);
  const fs::path path = dir / "three.png";
  cv::imwrite(path.string(), image);
  return path;
}

TEST(SceneCli, RenderTablesWritesARowAndAVisibleMaskPerObject) {
  const auto dir = scratch("render");
  const Output result =
      run("render -q --max-objects 4 -n 3 --width 320 --height 240 -o " + dir.string());
  ASSERT_EQ(result.exit_code, 0);
  std::ifstream labels(dir / "labels.csv");
  std::string line;
  std::getline(labels, line);  // provenance
  std::getline(labels, line);
  EXPECT_EQ(line, "file,color,shape,object,color_range,background,elongated,mask,placement");
  std::set<std::string> files;
  std::set<std::string> masks;
  std::size_t rows = 0;
  while (std::getline(labels, line)) {
    std::stringstream row(line);
    std::vector<std::string> cells;
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 9u) << line;
    files.insert(cells[0]);
    masks.insert(cells[7]);
    EXPECT_TRUE(cells[8] == "apart" || cells[8] == "touching" || cells[8] == "occluding");
    const cv::Mat mask = cv::imread((dir / cells[7]).string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(mask.empty()) << cells[7];
    EXPECT_GT(cv::countNonZero(mask), 100);
    ++rows;
  }
  EXPECT_EQ(files.size(), 3u);
  EXPECT_EQ(masks.size(), rows);  // one mask per object
  EXPECT_NE(result.out.find(std::to_string(rows) + " objects"), std::string::npos);
  EXPECT_EQ(run("render -q --min-objects 2 -o " + (dir / "x").string()).exit_code, 2);
}

TEST(SceneCli, ClassifyAllObjectsAnswersEveryObjectLeftToRight) {
  const auto dir = scratch("classify");
  const fs::path image = writeThreeObjects(dir);
  const Output result = run("classify --all-objects --json --mode fast " + image.string() +
                            " --debug " + (dir / "debug").string());
  ASSERT_EQ(result.exit_code, 0);
  const auto entries = nlohmann::json::parse(result.out).at("images");
  ASSERT_EQ(entries.size(), 3u);
  const char* colors[] = {"green", "yellow", "red"};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(entries[k]["object"], k + 1);
    EXPECT_EQ(entries[k]["objects"], 3);
    EXPECT_GT(entries[k]["color"][colors[k]].get<double>(), 0.5) << entries[k].dump();
    if (k > 0) {
      EXPECT_GT(entries[k]["box"][0], entries[k - 1]["box"][0]);
    }
  }
  EXPECT_TRUE(fs::exists(dir / "debug" / "three_objects.png"));
  // Without the flag the largest object alone, as always.
  const auto one = nlohmann::json::parse(run("classify --json --mode fast " + image.string()).out);
  ASSERT_EQ(one.at("images").size(), 1u);
  EXPECT_GT(one["images"][0]["color"]["red"].get<double>(), 0.5);
}

TEST(SceneCli, SessionTakesEveryObjectOfAPictureOneStepEach) {
  const auto dir = scratch("session");
  const fs::path image = writeThreeObjects(dir);
  std::ofstream(dir / "rewards.txt") << "+\n-\n+\n";
  const std::string kb = (dir / "kb.db").string();
  const int rc = hybridcat::test_support::runShell(
      std::string(HYBRIDCAT_CLI) + " session --all-objects --mode fast --figures " +
      (dir / "figures").string() + " --kb " + kb + " --rewards " + (dir / "rewards.txt").string() +
      " " + image.string() + " < /dev/null > " + (dir / "out.txt").string() + " 2> " +
      (dir / "err.txt").string());
  ASSERT_EQ(rc, 0);
  auto store = hybridcat::io::KnowledgeStore::open(kb);
  ASSERT_TRUE(store.ok()) << store.error().message;
  auto episodes = store->episodes();
  ASSERT_TRUE(episodes.ok());
  ASSERT_EQ(episodes->size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const std::string& source = (*episodes)[k].source;
    EXPECT_NE(source.find("object " + std::to_string(k + 1) + " of 3"), std::string::npos)
        << source;
  }
  EXPECT_TRUE(fs::exists(dir / "figures" / "three_objects.png"));
  std::ifstream err(dir / "err.txt");
  const std::string said{std::istreambuf_iterator<char>(err), std::istreambuf_iterator<char>()};
  EXPECT_NE(said.find("3 object(s), taken left to right"), std::string::npos) << said;
}

TEST(SceneCli, SceneEvalJsonAddsUpAndFiguresShowTheErrors) {
  const auto dir = scratch("eval");
  const Output result = run("scene-eval -q -n 6 --mode fast --max-objects 6 --json --figures " +
                            (dir / "figures").string());
  ASSERT_EQ(result.exit_code, 0);
  const auto json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json.at("provenance").at("format"), "hybridcat-scene-eval");
  const auto& all = json.at("all");
  const std::size_t objects = all.at("objects");
  EXPECT_EQ(json.at("answers").size(), objects);
  EXPECT_EQ(all.at("found").get<std::size_t>() + all.at("merged").get<std::size_t>() +
                all.at("partial").get<std::size_t>() + all.at("missed").get<std::size_t>(),
            objects);
  std::size_t by_size = 0;
  for (const auto& size : json.at("by_size")) by_size += size.at("objects").get<std::size_t>();
  EXPECT_EQ(by_size, objects);
  std::size_t with_errors = 0;
  std::set<std::size_t> scenes;
  for (const auto& answer : json.at("answers")) {
    if (!answer.at("found").get<bool>()) scenes.insert(answer.at("scene").get<std::size_t>());
  }
  for (const auto& entry : fs::directory_iterator(dir / "figures")) {
    (void)entry;
    ++with_errors;
  }
  EXPECT_GE(with_errors, scenes.size());
  EXPECT_EQ(run("scene-eval -q -n 2 --max-objects 20").exit_code, 2);
}

TEST(SceneCli, SceneEvalTakesLabeledPicturesOfTablesAndPerceptionEvalSendsThemThere) {
  const auto dir = scratch("labeled");
  ASSERT_EQ(run("render -q -o " + dir.string() + " -n 4 --max-objects 5 --width 320 --height 240")
                .exit_code,
            0);
  const std::string labels = (dir / "labels.csv").string();
  const Output labeled = run("scene-eval -q --mode fast --json --labels " + labels);
  ASSERT_EQ(labeled.exit_code, 0);
  const auto json = nlohmann::json::parse(labeled.out);
  EXPECT_EQ(json.at("labels"), labels);
  EXPECT_EQ(json.at("scenes"), 4);
  // The renders measured directly give the same figures.
  const Output rendered =
      run("scene-eval -q --mode fast --json -n 4 --width 320 --height 240 --max-objects 5");
  ASSERT_EQ(rendered.exit_code, 0);
  const auto direct = nlohmann::json::parse(rendered.out);
  EXPECT_EQ(json.at("all"), direct.at("all"));
  EXPECT_EQ(json.at("precision"), direct.at("precision"));
  // One answer a picture cannot measure a table: refused, naming where to go instead.
  const Output refused = hybridcat::test_support::captureCommand(
      std::string(HYBRIDCAT_CLI) + " perception-eval -q --labels " + labels + " 2>&1");
  EXPECT_EQ(refused.exit_code, 3);
  EXPECT_NE(refused.out.find("scene-eval --labels"), std::string::npos) << refused.out;
  // Rows without masks cannot tell a table's objects apart.
  std::ofstream(dir / "no_masks.csv") << "file,color,shape\ntable_00000.png,red,circular\n";
  EXPECT_EQ(run("scene-eval -q --labels " + (dir / "no_masks.csv").string()).exit_code, 3);
  EXPECT_EQ(run("scene-eval -q --labels " + labels + " --seed 3").exit_code, 2);
}

}  // namespace
