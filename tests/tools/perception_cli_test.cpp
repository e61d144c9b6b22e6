// Drives the perception commands of the built hybridcat binary: render, classify,
// perception-eval.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_process.h"
#include "hybridcat/learning/mlp_classifier.h"

namespace {

using Output = hybridcat::test_support::CliOutput;

Output run(const std::string& arguments) { return hybridcat::test_support::runCli(arguments); }

std::filesystem::path scratch(const std::string& name) {
  return hybridcat::test_support::scratchDirectory("hybridcat_perception_cli_", name);
}

TEST(PerceptionCli, ClassifyJsonHasOneEntryPerImageAndErrorsForBadOnes) {
  const auto dir = scratch("classify");
  ASSERT_EQ(run("render -q -n 4 --width 320 --height 240 -o " + dir.string()).exit_code, 0);
  std::ofstream(dir / "corrupt.png") << "not an image";
  const std::string images = (dir / "scene_00000.png").string() + " " +
                             (dir / "corrupt.png").string() + " " +
                             (dir / "scene_00003.png").string();
  const Output result = run("classify --json " + images + " --debug " + (dir / "debug").string());
  EXPECT_NE(result.exit_code, 0);  // one image could not be read
  const auto document = nlohmann::json::parse(result.out);
  EXPECT_EQ(document.at("provenance").at("format"), "hybridcat-classify");
  const auto& json = document.at("images");
  ASSERT_EQ(json.size(), 3u);
  // Scene 0 is a red apple and scene 3 a red box (render cycles kinds, then colors).
  EXPECT_EQ(json[0]["file"], (dir / "scene_00000.png").string());
  EXPECT_GT(json[0]["color"]["red"].get<double>(), 0.5);
  EXPECT_GT(json[0]["shape"]["circular"].get<double>(), 0.5);
  EXPECT_EQ(json[0]["inputs"]["color"].size(), 8u);
  EXPECT_EQ(json[0]["inputs"]["shape"].size(), 2u);
  EXPECT_TRUE(json[1].contains("error"));
  EXPECT_FALSE(json[1].contains("color"));
  EXPECT_GT(json[2]["shape"]["rectangular"].get<double>(), 0.5);
  for (const char* figure : {"_silhouette.png", "_quarters.png", "_shape.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "debug" / (std::string("scene_00000") + figure)));
  }
}

TEST(PerceptionCli, ClassifyAnImageWithoutAnObjectFails) {
  const auto dir = scratch("blank");
  // A uniform grey PPM: readable, but nothing on the table.
  std::ofstream ppm(dir / "blank.ppm", std::ios::binary);
  ppm << "P6\n64 48\n255\n" << std::string(64 * 48 * 3, '\x80');
  ppm.close();
  const Output result = run("classify --json " + (dir / "blank.ppm").string());
  EXPECT_EQ(result.exit_code, 3);
  const auto json = nlohmann::json::parse(result.out).at("images");
  ASSERT_EQ(json.size(), 1u);
  EXPECT_NE(json[0]["error"].get<std::string>().find("no object"), std::string::npos);
}

TEST(PerceptionCli, PerceptionEvalOnALabelsFileReportsThePapersTables) {
  const auto dir = scratch("eval");
  ASSERT_EQ(run("render -q -n 16 --other --width 320 --height 240 -o " + dir.string()).exit_code,
            0);
  const Output result = run("perception-eval -q --json --labels " + (dir / "labels.csv").string());
  ASSERT_EQ(result.exit_code, 0);
  const auto json = nlohmann::json::parse(result.out);
  for (const char* feature : {"color", "shape"}) {
    ASSERT_TRUE(json[feature].contains("accuracy")) << feature;
  }
  for (const char* color : {"red", "green", "yellow", "brown"}) {
    ASSERT_TRUE(json["color"].contains(color)) << color;
    for (const char* key : {"recall", "precision", "support"}) {
      EXPECT_TRUE(json["color"][color].contains(key)) << color << " " << key;
    }
  }
  // 16 renders with --other: 4 kinds x (4 known colors of the first 16 scenes).
  EXPECT_EQ(json["color"]["red"]["support"].get<int>() +
                json["color"]["green"]["support"].get<int>() +
                json["color"]["yellow"]["support"].get<int>() +
                json["color"]["brown"]["support"].get<int>(),
            16);
  EXPECT_EQ(json["shape"]["circular"]["support"], 8);
}

TEST(PerceptionCli, PerceptionEvalNamesTheImagesItMisread) {
  const auto dir = scratch("misread");
  ASSERT_EQ(run("render -q -n 8 --width 320 --height 240 -o " + dir.string()).exit_code, 0);
  // Relabel the first image with a color it does not have.
  std::ifstream in(dir / "labels.csv");
  std::string provenance;
  std::string header;
  std::string first;
  std::getline(in, provenance);
  EXPECT_EQ(provenance.rfind("# hybridcat ", 0), 0u) << provenance;
  std::getline(in, header);
  std::getline(in, first);
  std::stringstream rest;
  rest << in.rdbuf();
  in.close();
  std::vector<std::string> fields;
  std::stringstream row(first);
  for (std::string field; std::getline(row, field, ',');) fields.push_back(field);
  ASSERT_GE(fields.size(), 3u);
  const std::string file = fields[0];
  const std::string wrong = fields[1] == "green" ? "red" : "green";
  fields[1] = wrong;
  std::string relabeled;
  for (std::size_t i = 0; i < fields.size(); ++i) relabeled += (i ? "," : "") + fields[i];
  std::ofstream(dir / "labels.csv") << provenance << "\n"
                                    << header << "\n"
                                    << relabeled << "\n"
                                    << rest.str();
  const std::string labels = (dir / "labels.csv").string();

  const Output text = run("perception-eval -q --labels " + labels);
  ASSERT_EQ(text.exit_code, 0);
  EXPECT_NE(text.out.find(file + ": color " + wrong + " read as "), std::string::npos) << text.out;

  const Output result = run("perception-eval -q --json --labels " + labels);
  ASSERT_EQ(result.exit_code, 0);
  const auto json = nlohmann::json::parse(result.out);
  ASSERT_EQ(json["answers"].size(), 8u);
  const auto& answer = json["answers"][0];
  EXPECT_NE(answer["file"].get<std::string>().find(file), std::string::npos);
  EXPECT_EQ(answer["color"], wrong);
  EXPECT_NE(answer["color_answer"], wrong);
  EXPECT_TRUE(answer["shape_answer"].is_string());
  int misread = 0;
  for (const auto& entry : json["answers"]) misread += entry["color"] != entry["color_answer"];
  EXPECT_EQ(misread, 8 - static_cast<int>(json["color"]["accuracy"].get<double>() * 8 + 0.5));
}

TEST(PerceptionCli, ANegativeShadowTextureIsRefused) {
  EXPECT_EQ(run("perception-eval -q -n 1 --shadow-texture -1").exit_code, 2);
  EXPECT_EQ(run("classify --shadow-texture nan x.png").exit_code, 2);
}

TEST(PerceptionCli, PerceptionEvalKeepsUnknownColorsOnTheirOwnRow) {
  const auto dir = scratch("other");
  ASSERT_EQ(run("render -q -n 20 --other --width 320 --height 240 -o " + dir.string()).exit_code,
            0);
  const Output result = run("perception-eval -q --json --labels " + (dir / "labels.csv").string());
  ASSERT_EQ(result.exit_code, 0);
  const auto json = nlohmann::json::parse(result.out);
  ASSERT_TRUE(json["color"]["unknown"].contains("other"));
  int others = 0;
  for (const auto& n : json["color"]["unknown"]["other"]) others += n.get<int>();
  EXPECT_EQ(others, 4);
}

TEST(PerceptionCli, PerceptionEvalMeasuresWhatItCallsUnknown) {
  const auto dir = scratch("openset");
  ASSERT_EQ(run("render -q -n 20 --other --width 320 --height 240 -o " + dir.string()).exit_code,
            0);
  const std::string labels = (dir / "labels.csv").string();
  const Output result = run("perception-eval -q --json --labels " + labels);
  ASSERT_EQ(result.exit_code, 0);
  const auto json = nlohmann::json::parse(result.out);
  const auto& open_set = json.at("open_set");
  EXPECT_EQ(open_set["limit"], 1.0);
  // The curve counts the same objects at every limit, and a higher limit never calls more
  // objects unknown.
  ASSERT_GE(open_set["curve"].size(), 3u);
  int previous_unknown = 1 << 30;
  for (const auto& point : open_set["curve"]) {
    EXPECT_EQ(point["known"], 16);
    EXPECT_EQ(point["others"], 4);
    const int unknown = point["known_unknown"].get<int>() + point["others_unknown"].get<int>();
    EXPECT_LE(unknown, previous_unknown);
    previous_unknown = unknown;
  }
  // Per color at the limit: what the answers' novelty says.
  int others_unknown = 0;
  for (const auto& answer : json["answers"]) {
    ASSERT_TRUE(answer.contains("color_novelty")) << answer.dump();
    if (answer["color"] == "other") others_unknown += answer["color_novelty"].get<double>() > 1.0;
  }
  int listed = 0;
  for (const auto& group : open_set["colors"]) {
    if (!group["known"].get<bool>()) listed += group["unknown"].get<int>();
  }
  EXPECT_EQ(listed, others_unknown);
  // The text names the trade-off too.
  const Output text = run("perception-eval -q --labels " + labels);
  EXPECT_NE(text.out.find("other colors called unknown"), std::string::npos) << text.out;
  EXPECT_EQ(run("perception-eval -q --unknown-above 0 --labels " + labels).exit_code, 2);
}

TEST(PerceptionCli, ClassifySaysWhichColorsItDoesNotKnow) {
  const auto dir = scratch("classify-unknown");
  ASSERT_EQ(run("render -q -n 20 --other --width 320 --height 240 -o " + dir.string()).exit_code,
            0);
  const Output result = run("classify --json " + (dir / "scene_00016.png").string() + " " +
                            (dir / "scene_00000.png").string());
  ASSERT_EQ(result.exit_code, 0);
  const auto images = nlohmann::json::parse(result.out).at("images");
  ASSERT_EQ(images.size(), 2u);
  for (const auto& image : images) {
    ASSERT_TRUE(image.contains("novelty")) << image.dump();
    const bool unknown = !image["unknown"].empty();
    EXPECT_EQ(unknown, image["novelty"]["color"].get<double>() > 1.0);
  }
  const Output never =
      run("classify --json --unknown-above inf " + (dir / "scene_00016.png").string());
  ASSERT_EQ(never.exit_code, 0);
  EXPECT_TRUE(nlohmann::json::parse(never.out)["images"][0]["unknown"].empty());
}

TEST(PerceptionCli, PerceptionEvalRefusesALabelsFileWithoutTheColumns) {
  const auto dir = scratch("badlabels");
  std::ofstream(dir / "labels.csv") << "name,colour\na.png,red\n";
  const Output result = run("perception-eval -q --labels " + (dir / "labels.csv").string());
  EXPECT_NE(result.exit_code, 0);
}

TEST(PerceptionCli, RenderTakesItsColorsFromThePaletteAskedFor) {
  const auto dir = scratch("palette");
  ASSERT_EQ(
      run("render -q -n 8 --palette survey --width 320 --height 240 -o " + dir.string()).exit_code,
      0);
  std::ifstream labels(dir / "labels.csv");
  std::string line;
  std::getline(labels, line);  // provenance, naming the palette
  EXPECT_NE(line.find("configuration palette survey"), std::string::npos) << line;
  std::getline(labels, line);  // header
  int rows = 0;
  while (std::getline(labels, line)) {
    // file,color,shape,object,color_range,...: a survey name ends in the row's color.
    std::vector<std::string> cells;
    std::stringstream stream(line);
    for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(cell);
    ASSERT_GE(cells.size(), 5u) << line;
    EXPECT_TRUE(cells[4].ends_with(cells[1])) << line;
    EXPECT_NE(cells[4], "typical") << line;
    ++rows;
  }
  EXPECT_EQ(rows, 8);

  EXPECT_NE(run("render -q -n 1 --palette xkcd -o " + dir.string()).exit_code, 0);

  const Output eval = run("perception-eval -q --json -n 4 --palette survey");
  ASSERT_EQ(eval.exit_code, 0);
  const auto json = nlohmann::json::parse(eval.out);
  EXPECT_EQ(json["palette"], "survey");
  EXPECT_EQ(json["images"], 4);
  // The shipped models say they were trained on the ranges, whatever the renders here are.
  for (const char* feature : {"color", "shape"}) {
    EXPECT_EQ(
        json["models"][feature].get<std::string>().rfind("hybridcat train: palette ranges", 0), 0u);
  }
}

TEST(PerceptionCli, PerceptionEvalCrossValidatesTrainingOnTheLabeledPhotographs) {
  const auto dir = scratch("cross_validate");
  ASSERT_EQ(run("render -q -n 6 --width 320 --height 240 -o " + dir.string()).exit_code, 0);
  const std::string labels = (dir / "labels.csv").string();
  const Output result = run("perception-eval -q --json --labels " + labels +
                            " --cross-validate 3 --training-scenes 32 --photo-weight 5");
  ASSERT_EQ(result.exit_code, 0);
  const auto json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["cross_validation"]["folds"], 3);
  EXPECT_EQ(json["cross_validation"]["groups"], 6);  // render's labels have no group column
  EXPECT_EQ(json["cross_validation"]["photo_weight"], 5);
  std::size_t support = 0;
  for (const char* color : {"red", "green", "yellow", "brown"}) {
    support += json["color"][color]["support"].get<std::size_t>();
    EXPECT_EQ(json["renders_only"]["color"][color]["support"], json["color"][color]["support"]);
  }
  EXPECT_EQ(support, 6u);

  EXPECT_EQ(run("perception-eval -q --cross-validate 3").exit_code, 2);  // needs --labels
  // Options that would be ignored are refused.
  EXPECT_EQ(run("perception-eval -q --photo-weight 5").exit_code, 2);
  EXPECT_EQ(run("perception-eval -q --labels " + labels + " --seed 3").exit_code, 2);
  EXPECT_EQ(run("perception-eval -q --labels " + labels + " --palette survey").exit_code, 2);
  EXPECT_EQ(run("perception-eval -q --labels " + labels + " --cross-validate 7").exit_code, 2);
}

TEST(PerceptionCli, PerceptionEvalComparesTheNetworksWithTheNearestPictures) {
  const auto dir = scratch("neighbours");
  ASSERT_EQ(run("render -q -n 32 --width 320 --height 240 -o " + dir.string()).exit_code, 0);
  const std::string labels = (dir / "labels.csv").string();
  const Output result = run("perception-eval -q --json --labels " + labels + " --neighbours 3");
  ASSERT_EQ(result.exit_code, 0);
  const auto json = nlohmann::json::parse(result.out);
  const auto& neighbours = json["neighbours"];
  EXPECT_EQ(neighbours["k"], 3);
  EXPECT_EQ(neighbours["answers"].size(), 32u);
  for (const char* color : {"red", "green", "yellow", "brown"}) {
    EXPECT_EQ(neighbours["color"][color]["support"], json["color"][color]["support"]) << color;
  }
  // Renders of the four colors lie apart in a and b: far above the chance of 1 in 4.
  EXPECT_GT(neighbours["color"]["accuracy"].get<double>(), 0.75);

  const Output text = run("perception-eval -q --labels " + labels + " --neighbours 3");
  ASSERT_EQ(text.exit_code, 0);
  EXPECT_NE(text.out.find("3 nearest pictures of other objects"), std::string::npos);
  EXPECT_NE(text.out.find("neighbours P(Y=c|X=c)"), std::string::npos);

  EXPECT_EQ(run("perception-eval -q --neighbours 3").exit_code, 2);  // needs --labels
  EXPECT_EQ(run("perception-eval -q --labels " + labels + " --neighbours 0").exit_code, 2);
  EXPECT_EQ(
      run("perception-eval -q --labels " + labels + " --neighbours 3 --cross-validate 2").exit_code,
      2);
}

TEST(PerceptionCli, TrainRefusesAPhotographItCannotRead) {
  const auto dir = scratch("train_photos");
  std::ofstream(dir / "labels.csv") << "file,color,shape\nmissing.jpg,red,circular\n";
  const Output result = run("train -q --scenes 16 -o " + (dir / "models").string() + " --photos " +
                            (dir / "labels.csv").string());
  EXPECT_NE(result.exit_code, 0);
  EXPECT_FALSE(std::filesystem::exists(dir / "models" / "color_mlp.yml"));
}

TEST(PerceptionCli, TrainNamesThePhotographsWithoutTheirDirectory) {
  // A photograph set gives the same model files wherever it lies, so its directory must not
  // reach them.
  const auto dir = scratch("train_photos_anywhere");
  const std::string set = (dir / "somewhere" / "set").string();
  ASSERT_EQ(run("render -q -n 4 --width 320 --height 240 -o " + set).exit_code, 0);
  ASSERT_EQ(run("train -q --scenes 16 --iterations 20 --photo-weight 3 -o " +
                (dir / "models").string() + " --photos " + set + "/labels.csv")
                .exit_code,
            0);
  std::ifstream model(dir / "models" / "color_mlp.yml");
  const std::string text((std::istreambuf_iterator<char>(model)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("plus 4 photographs of labels.csv weighted 3"), std::string::npos);
  EXPECT_EQ(text.find("somewhere"), std::string::npos);
}

TEST(PerceptionCli, TrainAdaptsTheShippedModelsToPhotographsInPlaceOfRetraining) {
  const auto dir = scratch("adapt");
  const std::string set = (dir / "set").string();
  ASSERT_EQ(run("render -q -n 8 --width 320 --height 240 -o " + set).exit_code, 0);
  const std::string labels = set + "/labels.csv";
  const std::string models = (dir / "adapted").string();
  const Output adapted = run("train --adapt --photos " + labels + " -o " + models);
  ASSERT_EQ(adapted.exit_code, 0);
  EXPECT_NE(adapted.out.find("adapted the shipped models to 8 photographs"), std::string::npos)
      << adapted.out;
  // The networks are the shipped ones; the color model names the photographs it was adapted to.
  std::ifstream model(dir / "adapted" / "color_mlp.yml");
  const std::string text((std::istreambuf_iterator<char>(model)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("adapted to 8 photographs of labels.csv"), std::string::npos);
  auto adapted_model =
      hybridcat::learning::MlpClassifier::load((dir / "adapted" / "color_mlp.yml").string());
  ASSERT_TRUE(adapted_model.ok()) << adapted_model.error().message;
  ASSERT_NE(adapted_model->novelty(), nullptr);
  EXPECT_EQ(adapted_model->novelty()->siteExampleCount(), 16u);  // 8 pictures, 2 modes each
  // Its own pictures are answered by their examples, with their labels.
  const Output seen = run("classify --json --models " + models + " " + set + "/scene_00000.png");
  ASSERT_EQ(seen.exit_code, 0);
  const auto image = nlohmann::json::parse(seen.out)["images"][0];
  EXPECT_EQ(image["by_example"], nlohmann::json::array({"color"})) << image.dump();
  // Photographs of none of the four colors adapt nothing: refused, no model written.
  std::ofstream(dir / "others.csv") << "file,color,shape\n"
                                    << set << "/scene_00000.png,other,circular\n";
  const Output none = run("train --adapt --photos " + (dir / "others.csv").string() + " -o " +
                          (dir / "none").string());
  EXPECT_EQ(none.exit_code, 3);
  EXPECT_FALSE(std::filesystem::exists(dir / "none" / "color_mlp.yml"));
  // --adapt needs photographs, --from only goes with --adapt.
  EXPECT_EQ(run("train --adapt -o " + models).exit_code, 2);
  EXPECT_EQ(run("train --from " + models + " -o " + models).exit_code, 2);
}

TEST(PerceptionCli, SortImagesVariantPerceivesWithTheModelsAskedFor) {
  const std::string sort = "sort --variant images --objects 12 --permutations 2 --json";
  const Output shipped = run(sort);
  ASSERT_EQ(shipped.exit_code, 0);
  // The model files the shipped models were compiled from see exactly the same objects.
  const Output from_files = run(sort + " --models " + HYBRIDCAT_MODELS_DIR);
  ASSERT_EQ(from_files.exit_code, 0);
  const auto shipped_json = nlohmann::json::parse(shipped.out);
  const auto files_json = nlohmann::json::parse(from_files.out);
  EXPECT_EQ(files_json["runs"], shipped_json["runs"]);
  EXPECT_EQ(files_json["summary"], shipped_json["summary"]);
  EXPECT_NE(files_json["input"].get<std::string>().find("with the models of"), std::string::npos);

  const auto dir = scratch("sort_models");
  std::filesystem::create_directories(dir / "broken");
  std::ofstream(dir / "broken" / "color_mlp.yml") << "not a model";
  std::filesystem::copy_file(std::string(HYBRIDCAT_MODELS_DIR) + "/shape_mlp.yml",
                             dir / "broken" / "shape_mlp.yml",
                             std::filesystem::copy_options::overwrite_existing);
  const Output broken = run(sort + " --models " + (dir / "broken").string());
  EXPECT_NE(broken.exit_code, 0);
  EXPECT_TRUE(broken.out.empty());
  EXPECT_EQ(
      run("stream --variant images --objects 6 --models " + (dir / "missing").string()).exit_code,
      4);
}

}  // namespace
