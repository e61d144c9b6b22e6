#include "hybridcat/session/object_source.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

namespace hybridcat::session {
namespace {

using Kind = SourceItem::Kind;

std::vector<SourceItem> drain(ObjectSource& source, std::vector<std::string>* errors = nullptr) {
  std::vector<SourceItem> items;
  for (int guard = 0; guard < 100; ++guard) {
    auto next = source.next();
    if (!next) {
      if (errors) errors->push_back(next.error().message);
      continue;
    }
    if (!*next) break;
    items.push_back(std::move(**next));
  }
  return items;
}

std::filesystem::path scratch(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("hybridcat_sources_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

void writePicture(const std::filesystem::path& path) {
  cv::Mat image(64, 64, CV_8UC3, cv::Scalar(200, 200, 200));
  ASSERT_TRUE(cv::imwrite(path.string(), image));
}

TEST(TypedLinesSource, ValuesCommandsCommentsAndTheEnd) {
  std::istringstream in(
      "# a comment\n"
      "1 0 0 0 1 0\n"
      "\n"
      "0,1,0,0;0,1\n"
      "show\n"
      "1 0 0 zero 1 0\n"
      "0 0 1 0 0 1\n"
      "quit\n"
      "1 0 0 0 1 0\n");
  int prompts = 0;
  TypedLinesSource source(in, Schema::sortingScenario(), nullptr, [&] { ++prompts; });
  std::vector<std::string> errors;
  const auto items = drain(source, &errors);
  ASSERT_EQ(items.size(), 4u);
  EXPECT_EQ(items[0].kind, Kind::Values);
  EXPECT_EQ(items[0].source, "stdin:2");
  EXPECT_EQ(items[0].values, (std::vector<double>{1, 0, 0, 0, 1, 0}));
  EXPECT_EQ(items[1].values, (std::vector<double>{0, 1, 0, 0, 0, 1}));
  EXPECT_EQ(items[2].kind, Kind::Command);
  EXPECT_EQ(items[2].command, "show");
  EXPECT_EQ(items[3].source, "stdin:7");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("input line 6: 'zero' is not a number"), std::string::npos);
  EXPECT_EQ(prompts, 8);  // one per line read, the blank one and the comment included
}

TEST(TypedLinesSource, ALineNamingAPictureIsAnImage) {
  const auto dir = scratch("typed");
  writePicture(dir / "apple.png");
  std::istringstream in((dir / "apple.png").string() + "\n" + (dir / "missing.jpg").string() +
                        "\n");
  TypedLinesSource source(in, Schema::sortingScenario());
  const auto items = drain(source);
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[0].kind, Kind::Image);
  ASSERT_TRUE(items[0].image.ok());
  EXPECT_EQ(items[0].image->cols, 64);
  EXPECT_EQ(items[1].kind, Kind::Image);
  ASSERT_FALSE(items[1].image.ok());
  EXPECT_EQ(items[1].image.error().code, ErrorCode::IoError);
  std::filesystem::remove_all(dir);
}

TEST(StreamSource, ObjectsWithTheirCorrectActions) {
  ObjectStream stream{Schema::sortingScenario(), ActionSet::sortingScenario(), {}};
  stream.items.push_back({{1, 0, 0, 0, 1, 0}, "red-apple", 1});
  stream.items.push_back({{0, 0, 1, 0, 0, 1}, "", 0});
  StreamSource source(stream, "s.csv");
  const auto items = drain(source);
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[0].source, "s.csv:1 red-apple");
  EXPECT_EQ(items[0].correct_action, 1u);
  EXPECT_EQ(items[1].source, "s.csv:2");
  EXPECT_EQ(items[1].values, stream.items[1].values);
}

TEST(ImageFilesSource, EveryFileInOrder) {
  const auto dir = scratch("files");
  writePicture(dir / "b.png");
  ImageFilesSource source({(dir / "b.png").string(), (dir / "nothing.png").string()});
  const auto items = drain(source);
  ASSERT_EQ(items.size(), 2u);
  EXPECT_TRUE(items[0].image.ok());
  EXPECT_EQ(items[0].source.rfind((dir / "b.png").string() + " (fnv1a-64:", 0), 0u);
  EXPECT_FALSE(items[1].image.ok());
  EXPECT_EQ(items[1].source, (dir / "nothing.png").string());  // nothing read, nothing hashed
  std::filesystem::remove_all(dir);
}

TEST(WatchedFolderSource, TakesNewPicturesOnlyOnceTheyStopGrowing) {
  const auto dir = scratch("watch");
  writePicture(dir / "old.png");
  auto source = WatchedFolderSource::start(dir, std::chrono::milliseconds(5)).value();
  writePicture(dir / "z.png");
  writePicture(dir / "a.png");
  std::ofstream(dir / "notes.txt") << "not a picture";
  auto first = source.next().value();
  auto second = source.next().value();
  ASSERT_TRUE(first && second);
  // Each named by its path and its bytes' hash: the same picture under two names.
  EXPECT_EQ(first->source.rfind((dir / "a.png").string() + " (fnv1a-64:", 0), 0u) << first->source;
  EXPECT_EQ(second->source.rfind((dir / "z.png").string() + " (fnv1a-64:", 0), 0u);
  EXPECT_EQ(first->source.substr(first->source.find('(')),
            second->source.substr(second->source.find('(')));
  EXPECT_TRUE(first->image.ok());
  std::filesystem::remove_all(dir);
}

TEST(WatchedFolderSource, AMissingFolderIsAnIoError) {
  const auto started =
      WatchedFolderSource::start("/nonexistent/hybridcat", std::chrono::seconds(1));
  ASSERT_FALSE(started.ok());
  EXPECT_EQ(started.error().code, ErrorCode::IoError);
  EXPECT_NE(started.error().message.find("/nonexistent/hybridcat"), std::string::npos);
}

TEST(ParseValues, NamesWhatIsWrong) {
  const Schema schema = Schema::sortingScenario();
  EXPECT_EQ(parseValues("1 0 0 0 1 0", schema).value().size(), 6u);
  EXPECT_FALSE(parseValues("1 0 0", schema).ok());
  const auto range = parseValues("2 0 0 0 1 0", schema);
  ASSERT_FALSE(range.ok());
  EXPECT_NE(range.error().message.find("red"), std::string::npos);
}

}  // namespace
}  // namespace hybridcat::session
