#include "hybridcat/eval/perception/feature_neighbours.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace hybridcat::eval::perception {
namespace {

// A labeled set built by hand: each picture's labels, object and classifier inputs (a color
// point in two dimensions, one shape value).
struct Picture {
  std::string color;
  std::string shape;
  std::string group;
  std::vector<float> color_inputs;  // empty: perception found no object
  float shape_input = 0.0f;
};

struct LabeledSet {
  PerceptionEvaluation perceived;
  std::vector<io::LabelRow> rows;
};

LabeledSet labeledSet(const std::vector<Picture>& pictures) {
  LabeledSet set;
  set.perceived.color = ConfusionMatrix({"red", "green"});
  set.perceived.shape = ConfusionMatrix({"circular", "rectangular"});
  set.perceived.images = pictures.size();
  for (std::size_t i = 0; i < pictures.size(); ++i) {
    const Picture& p = pictures[i];
    ImageAnswer answer;
    answer.name = "picture " + std::to_string(i);
    answer.color = p.color;
    answer.shape = p.shape;
    if (!p.color_inputs.empty()) {
      // What the networks answered does not matter here; the neighbours answer anew.
      answer.color_answer = "red";
      answer.shape_answer = "circular";
      answer.inputs = {p.color_inputs, {p.shape_input}};
    }
    set.perceived.answers.push_back(answer);
    set.rows.push_back({answer.name, p.color, p.shape, "", p.group, ""});
  }
  return set;
}

const ImageAnswer& answerOf(const PerceptionEvaluation& evaluation, std::size_t picture) {
  return evaluation.answers.at(picture);
}

TEST(ClassifyByNeighbours, APictureAmongAnotherClassIsCalledThatClass) {
  const LabeledSet set = labeledSet({
      {"red", "circular", "a", {0.0f, 0.0f}, 0.9f},
      {"red", "circular", "b", {0.2f, 0.0f}, 0.9f},
      {"red", "circular", "c", {0.1f, 0.1f}, 0.9f},
      {"green", "rectangular", "d", {5.0f, 5.0f}, 0.1f},
      {"green", "rectangular", "e", {5.1f, 5.0f}, 0.1f},
      {"red", "rectangular", "f", {5.05f, 5.3f}, 0.1f},  // a red that looks green
  });
  auto result = classifyByNeighbours(set.perceived, set.rows, 1);
  ASSERT_TRUE(result) << result.error().message;
  EXPECT_EQ(answerOf(*result, 0).color_answer, "red");
  EXPECT_EQ(answerOf(*result, 3).color_answer, "green");
  EXPECT_EQ(answerOf(*result, 5).color_answer, "green");
  EXPECT_EQ(answerOf(*result, 5).shape_answer, "rectangular");
  EXPECT_EQ(result->color.counts()[0][0], 3u);  // three reds called red
  EXPECT_EQ(result->color.counts()[0][1], 1u);  // one red called green
  EXPECT_DOUBLE_EQ(result->color.accuracy(), 5.0 / 6.0);
  EXPECT_DOUBLE_EQ(result->shape.accuracy(), 1.0);
}

TEST(ClassifyByNeighbours, PicturesOfOneObjectAreNotEachOthersNeighbours) {
  std::vector<Picture> pictures{
      {"green", "circular", "twin", {10.0f, 10.0f}, 0.9f},
      {"green", "circular", "twin", {10.0f, 10.0f}, 0.9f},
      {"red", "circular", "r1", {3.0f, 3.0f}, 0.9f},
      {"red", "circular", "r2", {3.5f, 3.0f}, 0.9f},
      {"green", "circular", "g", {30.0f, 30.0f}, 0.9f},
  };
  const LabeledSet grouped = labeledSet(pictures);
  auto result = classifyByNeighbours(grouped.perceived, grouped.rows, 1);
  ASSERT_TRUE(result) << result.error().message;
  EXPECT_EQ(answerOf(*result, 0).color_answer, "red");  // its twin is not asked
  EXPECT_EQ(answerOf(*result, 1).color_answer, "red");

  for (Picture& picture : pictures) picture.group.clear();  // every picture its own object
  const LabeledSet ungrouped = labeledSet(pictures);
  result = classifyByNeighbours(ungrouped.perceived, ungrouped.rows, 1);
  ASSERT_TRUE(result) << result.error().message;
  EXPECT_EQ(answerOf(*result, 0).color_answer, "green");
}

TEST(ClassifyByNeighbours, TheMajorityOfKNeighboursDecides) {
  const LabeledSet set = labeledSet({
      {"red", "circular", "query", {0.0f, 0.0f}, 0.9f},
      {"green", "circular", "g", {0.5f, 0.0f}, 0.9f},  // the nearest one
      {"red", "circular", "r1", {1.0f, 0.0f}, 0.9f},
      {"red", "circular", "r2", {0.0f, 1.2f}, 0.9f},
      {"green", "circular", "far", {40.0f, 40.0f}, 0.9f},
  });
  auto one = classifyByNeighbours(set.perceived, set.rows, 1);
  auto three = classifyByNeighbours(set.perceived, set.rows, 3);
  ASSERT_TRUE(one && three);
  EXPECT_EQ(answerOf(*one, 0).color_answer, "green");
  EXPECT_EQ(answerOf(*three, 0).color_answer, "red");
}

TEST(ClassifyByNeighbours, UnansweredAndUnknownPicturesAreNoNeighbours) {
  const LabeledSet set = labeledSet({
      {"red", "circular", "a", {0.0f, 0.0f}, 0.9f},
      {"other", "circular", "o", {5.0f, 5.0f}, 0.9f},  // a color outside the classes
      {"green", "circular", "g", {12.0f, 12.0f}, 0.9f},
      {"green", "circular", "lost", {}, 0.0f},  // no object found
      {"red", "circular", "b", {5.1f, 5.1f}, 0.9f},
  });
  auto result = classifyByNeighbours(set.perceived, set.rows, 1);
  ASSERT_TRUE(result) << result.error().message;
  // The nearest picture to b is the unknown one; only the known ones count.
  EXPECT_EQ(answerOf(*result, 4).color_answer, "red");
  EXPECT_TRUE(answerOf(*result, 3).color_answer.empty());
  EXPECT_EQ(result->color.counts()[1][2], 1u);  // the lost green in the "none" column
  ASSERT_EQ(result->color.unknown().count("other"), 1u);
  EXPECT_EQ(answerOf(*result, 1).color_answer, "red");  // the unknown is answered
}

TEST(ClassifyByNeighbours, RefusesNoNeighboursAndMismatchedRows) {
  const LabeledSet set = labeledSet({{"red", "circular", "a", {0.0f, 0.0f}, 0.9f},
                                     {"green", "circular", "b", {1.0f, 1.0f}, 0.9f}});
  auto none = classifyByNeighbours(set.perceived, set.rows, 0);
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().message.find("at least 1"), std::string::npos);
  std::vector<io::LabelRow> fewer = set.rows;
  fewer.pop_back();
  auto mismatched = classifyByNeighbours(set.perceived, fewer, 1);
  ASSERT_FALSE(mismatched);
  EXPECT_NE(mismatched.error().message.find("2 answers for 1 labeled rows"), std::string::npos);
}

}  // namespace
}  // namespace hybridcat::eval::perception
