// Drives the built hybridcat binary as a user would.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_process.h"

namespace {

using Output = hybridcat::test_support::CliOutput;

Output run(const std::string& arguments) { return hybridcat::test_support::runCli(arguments); }

std::filesystem::path scratch(const std::string& name) {
  return hybridcat::test_support::scratchDirectory("hybridcat_cli_test_", name);
}

Output runForErrors(const std::string& arguments) {
  return hybridcat::test_support::runCliForErrors(arguments);
}

TEST(Cli, SortJsonHasTheSummary) {
  const Output result = run("sort --variant uncertain --permutations 5 --json --quiet");
  ASSERT_EQ(result.exit_code, 0);
  const auto json = nlohmann::json::parse(result.out);
  for (const char* key : {"wrong_actions", "steps_to_desired", "lower_bound"}) {
    ASSERT_TRUE(json["summary"].contains(key)) << key;
    EXPECT_TRUE(json["summary"][key].contains("median"));
    EXPECT_TRUE(json["summary"][key].contains("p10"));
    EXPECT_TRUE(json["summary"][key].contains("p90"));
  }
  EXPECT_TRUE(json["summary"].contains("reached_fraction"));
  ASSERT_EQ(json["runs"].size(), 5u);
  EXPECT_TRUE(json["runs"][0].contains("wrong_actions"));
  EXPECT_TRUE(json["runs"][0].contains("categories"));
}

TEST(Cli, SortReportsTheBaselineOnTheSameOrders) {
  const Output result = run("sort --variant continuous --permutations 5 --json --quiet");
  ASSERT_EQ(result.exit_code, 0);
  const auto summary = nlohmann::json::parse(result.out)["summary"];
  ASSERT_TRUE(summary.contains("baseline_linucb_wrong_actions"));
  EXPECT_GT(summary["baseline_linucb_wrong_actions"]["median"].get<double>(), 0.0);
  const Output table = run("sort --variant continuous --permutations 5 --quiet");
  EXPECT_NE(table.out.find("LinUCB baseline: wrong actions"), std::string::npos);
}

TEST(Cli, RuleChangeInAStreamFileIsTheSameAsInSort) {
  const auto dir = scratch("rule_change");
  const auto file = (dir / "objects.csv").string();
  const std::string change = " --objects 60 --rule-change 30:brown-apple=fruit-basket";
  ASSERT_EQ(run("stream --seed 3 -o " + file + change).exit_code, 0);
  const Output from_file = run("sort --stream " + file + " --seed 3 --json");
  const Output generated = run("sort --seed 3 --permutations 2 --json --quiet" + change);
  ASSERT_EQ(from_file.exit_code, 0);
  ASSERT_EQ(generated.exit_code, 0);
  const auto a = nlohmann::json::parse(from_file.out)["runs"][0];
  const auto b = nlohmann::json::parse(generated.out)["runs"][0];
  // The file carries the changed actions but not where the change was, so only sort measures
  // around it; every other figure is the same.
  auto without_change = b;
  without_change.erase("rule_change");
  EXPECT_EQ(a, without_change);
  const auto summary = nlohmann::json::parse(generated.out)["summary"];
  ASSERT_TRUE(summary.contains("rule_change"));
  EXPECT_TRUE(summary["rule_change"].contains("objects_to_stable"));
  ASSERT_TRUE(b.contains("rule_change"));
  EXPECT_EQ(
      b["rule_change"]["wrong_before"].get<int>() + b["rule_change"]["wrong_after"].get<int>(),
      b["wrong_actions"].get<int>());
  // The CSV has the same figures.
  const Output csv = run("sort --seed 3 --permutations 2 --csv --quiet" + change);
  ASSERT_EQ(csv.exit_code, 0);
  EXPECT_NE(csv.out.find(",objects_to_stable,"), std::string::npos);
}

TEST(Cli, FlippedRewardsAreTracedAndCountedAgainstTheTrueMap) {
  const Output result = run("sort --flip-rewards 0.2 --permutations 3 --json --trace --quiet");
  ASSERT_EQ(result.exit_code, 0);
  const auto json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["reward_flip_rate"].get<double>(), 0.2);
  EXPECT_NE(json["input"].get<std::string>().find("20% of rewards flipped"), std::string::npos);
  int flipped = 0, steps = 0;
  for (const auto& run : json["runs"]) {
    int wrong = 0;
    for (const auto& step : run["trace"]) {
      ++steps;
      flipped += step.value("reward_flipped", false);
      // Wrong against the true map, whatever the supervisor said.
      EXPECT_EQ(step["wrong"].get<bool>(), step["action"] != step["correct_action"]);
      wrong += step["wrong"].get<bool>();
    }
    EXPECT_EQ(run["wrong_actions"].get<int>(), wrong);
  }
  EXPECT_GT(flipped, steps / 10);
  EXPECT_LT(flipped, steps * 3 / 10);
  const Output table = run("sort --flip-rewards 0.2 --permutations 1 --trace --quiet");
  EXPECT_NE(table.out.find("(flipped)"), std::string::npos);
  const Output honest = run("sort --permutations 3 --json --quiet");
  EXPECT_FALSE(nlohmann::json::parse(honest.out).contains("reward_flip_rate"));
  const Output bad = runForErrors("sort --flip-rewards 1.5 --quiet");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.out.find("--flip-rewards"), std::string::npos);
}

TEST(Cli, BadRuleChangesAndFamiliesAreNamed) {
  const Output unknown_type = runForErrors("sort --rule-change 5:blue-apple=toy-box --quiet");
  EXPECT_EQ(unknown_type.exit_code, 2);
  EXPECT_NE(unknown_type.out.find("blue-apple"), std::string::npos);
  const Output unknown_family = runForErrors("sort --family chess --quiet");
  EXPECT_EQ(unknown_family.exit_code, 2);
  EXPECT_NE(unknown_family.out.find("chess"), std::string::npos);
  const Output images = run("sort --family sizes --variant images --quiet");
  EXPECT_EQ(images.exit_code, 2);
}

TEST(Cli, TransferComparesBothStartsForEveryHandOverTask) {
  const Output table = run("transfer --variant uncertain --permutations 4 --quiet");
  ASSERT_EQ(table.exit_code, 0);
  for (const char* task : {"color=red", "color=brown", "shape=circular", "shape=rectangular"}) {
    EXPECT_NE(table.out.find(task), std::string::npos) << task;
  }
  EXPECT_NE(table.out.find("from scratch"), std::string::npos);
  const Output json =
      run("transfer --family sizes --hand-over size=large --permutations 4 --json --quiet");
  ASSERT_EQ(json.exit_code, 0);
  const auto parsed = nlohmann::json::parse(json.out);
  ASSERT_EQ(parsed["tasks"].size(), 1u);
  const auto& task = parsed["tasks"][0];
  EXPECT_EQ(task["hand_over"], "size=large");
  EXPECT_EQ(task["runs"], 4);
  EXPECT_EQ(task["transfer_better"].get<int>() + task["equal"].get<int>() +
                task["transfer_worse"].get<int>(),
            4);
  EXPECT_TRUE(task.contains("baseline_wrong_actions"));
  const Output bad_task = runForErrors("transfer --hand-over size=large --quiet");
  EXPECT_EQ(bad_task.exit_code, 2);
  EXPECT_NE(bad_task.out.find("no feature 'size'"), std::string::npos) << bad_task.out;
  const Output bad_weights = runForErrors("transfer --weights some --quiet");
  EXPECT_EQ(bad_weights.exit_code, 2);
  EXPECT_NE(bad_weights.out.find("reset, keep"), std::string::npos) << bad_weights.out;
}

TEST(Cli, EveryFamilyRuns) {
  for (const char* family : {"sizes", "five-actions", "conjunction", "late-type"}) {
    const Output result =
        run(std::string("sort --family ") + family + " --permutations 3 --json --quiet");
    ASSERT_EQ(result.exit_code, 0) << family;
    const auto json = nlohmann::json::parse(result.out);
    EXPECT_NE(json["input"].get<std::string>().find(family), std::string::npos);
  }
}

TEST(Cli, StreamFileReproducesTheFirstSortRun) {
  const auto dir = scratch("stream");
  const auto file = (dir / "objects.csv").string();
  ASSERT_EQ(run("stream --variant uncertain --seed 7 -o " + file).exit_code, 0);
  const Output from_file = run("sort --stream " + file + " --seed 7 --json");
  const Output generated = run("sort --variant uncertain --seed 7 --permutations 3 --json --quiet");
  ASSERT_EQ(from_file.exit_code, 0);
  ASSERT_EQ(generated.exit_code, 0);
  const auto a = nlohmann::json::parse(from_file.out)["runs"][0];
  const auto b = nlohmann::json::parse(generated.out)["runs"][0];
  EXPECT_EQ(a, b);
}

TEST(Cli, RedrawnStreamFileReproducesTheFirstRedrawnSortRun) {
  const auto dir = scratch("redrawn_stream");
  const auto file = (dir / "objects.csv").string();
  ASSERT_EQ(run("stream --variant uncertain --redraw --seed 7 -o " + file).exit_code, 0);
  const Output from_file = run("sort --stream " + file + " --seed 7 --json");
  const Output generated =
      run("sort --variant uncertain --seed 7 --permutations 3 --redraw --json --quiet");
  ASSERT_EQ(from_file.exit_code, 0);
  ASSERT_EQ(generated.exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(from_file.out)["runs"][0],
            nlohmann::json::parse(generated.out)["runs"][0]);
  EXPECT_EQ(run("stream --variant uncertain --redraw --permutation 0").exit_code, 2);
}

TEST(Cli, MalformedStreamNamesLineAndColumn) {
  const auto dir = scratch("malformed");
  const auto file = (dir / "bad.csv").string();
  std::ofstream(file) << "color_red,color_green,correct_action\n1,0,toy-box\n0,x,toy-box\n";
  const std::string command =
      std::string(HYBRIDCAT_CLI) + " sort --stream " + file + " 2>&1 >/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::array<char, 4096> buffer{};
  std::string err(buffer.data(), fread(buffer.data(), 1, buffer.size(), pipe));
  const int status = pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(status), 3);
  EXPECT_NE(err.find("bad.csv:3: column 2 (color_green)"), std::string::npos) << err;
}

TEST(Cli, SortRedrawGivesEveryOrderObjectsOfItsOwn) {
  const Output fixed = run("sort --variant uncertain --permutations 4 --json --quiet");
  const Output redrawn = run("sort --variant uncertain --permutations 4 --redraw --json --quiet");
  ASSERT_EQ(fixed.exit_code, 0);
  ASSERT_EQ(redrawn.exit_code, 0);
  const auto a = nlohmann::json::parse(fixed.out);
  const auto b = nlohmann::json::parse(redrawn.out);
  EXPECT_NE(b["input"].get<std::string>().find("drawn anew for every order"), std::string::npos);
  EXPECT_EQ(a["input"].get<std::string>().find("drawn anew"), std::string::npos);
  EXPECT_NE(a["runs"], b["runs"]);
  // A stream's objects are what they are: nothing to redraw.
  const auto dir = scratch("redraw");
  const auto file = (dir / "objects.csv").string();
  ASSERT_EQ(run("stream --variant exact -o " + file).exit_code, 0);
  EXPECT_EQ(run("sort --stream " + file + " --redraw").exit_code, 2);
}

TEST(Cli, BadParameterIsAUsageError) {
  EXPECT_EQ(run("sort --set theta_mc=7").exit_code, 2);
  EXPECT_EQ(run("sort --set nonsense=1").exit_code, 2);
  EXPECT_EQ(run("sort --config fancy").exit_code, 2);
  // Errors CLI11 finds itself get the same code: an unknown option, a missing value.
  EXPECT_EQ(run("sort --no-such-option").exit_code, 2);
  EXPECT_EQ(run("sort --permutations").exit_code, 2);
  EXPECT_EQ(run("sort --help").exit_code, 0);
}

TEST(Cli, SweepWritesTableAndFigures) {
  const auto dir = scratch("sweep");
  const Output result =
      run("sweep --out " + dir.string() +
          " --theta-mc 0.2:0.4:0.1 --delta-aw 0:0.1:0.05 --permutations 3 --quiet");
  ASSERT_EQ(result.exit_code, 0);
  EXPECT_NE(result.out.find("LinUCB wrong"), std::string::npos);
  std::ifstream csv(dir / "sweep.csv");
  std::string line;
  int rows = -1;  // header
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("# hybridcat ", 0), 0u) << line;
  EXPECT_NE(line.find("format hybridcat-sweep 1"), std::string::npos) << line;
  while (std::getline(csv, line)) ++rows;
  // Variants (exact, uncertain, continuous, images) x theta_mc x delta_aw.
  EXPECT_EQ(rows, 4 * 3 * 3);
  EXPECT_GT(std::filesystem::file_size(dir / "sweep.png"), 1000u);
  EXPECT_GT(std::filesystem::file_size(dir / "sweep.svg"), 1000u);
}

TEST(Cli, WcstJsonHasTheSummary) {
  const Output result = run("wcst --seeds 6 --json --quiet");
  ASSERT_EQ(result.exit_code, 0);
  const auto json = nlohmann::json::parse(result.out);
  for (const char* key : {"cards", "errors", "perseverative_errors", "categories_completed"}) {
    ASSERT_TRUE(json["summary"].contains(key)) << key;
    EXPECT_TRUE(json["summary"][key].contains("median"));
    EXPECT_TRUE(json["summary"][key].contains("p10"));
    EXPECT_TRUE(json["summary"][key].contains("p90"));
  }
  EXPECT_EQ(json["summary"]["completed_fraction"], 1.0);
  EXPECT_EQ(json["tests"].size(), 6u);
  EXPECT_EQ(json["learner"]["theta_mc"], 1.0);
}

TEST(Cli, WcstPlotsOneTest) {
  const auto dir = scratch("wcst");
  ASSERT_EQ(run("wcst --seeds 2 --quiet --plot " + dir.string()).exit_code, 0);
  for (const char* file : {"wcst_weights.png", "wcst_weights.svg", "wcst_errors.png"}) {
    EXPECT_GT(std::filesystem::file_size(dir / file), 1000u) << file;
  }
  EXPECT_EQ(run("wcst --agent sorcerer").exit_code, 2);
}

TEST(Cli, PlotsIntoARelativeDirectory) {
  // gnuplot runs inside the output directory; its log must still land there.
  const auto dir = scratch("wcst_relative");
  ASSERT_EQ(
      hybridcat::test_support::runShell("cd " + dir.string() + " && " + HYBRIDCAT_CLI +
                                        " wcst --seeds 2 --quiet --plot plots > /dev/null 2>&1"),
      0);
  EXPECT_GT(std::filesystem::file_size(dir / "plots" / "wcst_weights.png"), 1000u);
  EXPECT_TRUE(std::filesystem::exists(dir / "plots" / "wcst.gp.log"));
}

TEST(Cli, KnowledgeStoreShowExportImportGraph) {
  const auto dir = scratch("kb");
  const std::string kb = (dir / "kb.db").string();
  const std::string csv = (dir / "objects.csv").string();
  ASSERT_EQ(run("stream --seed 2 -o " + csv).exit_code, 0);
  ASSERT_EQ(run("session --quiet --kb " + kb + " --stream " + csv).exit_code, 0);

  const Output show = run("kb --kb " + kb + " show --json");
  ASSERT_EQ(show.exit_code, 0);
  const auto json = nlohmann::json::parse(show.out);
  EXPECT_EQ(json["episodes"], 100);
  EXPECT_EQ(json["categories"].size(), 3u);  // the finished scenario's desired categories
  EXPECT_TRUE(json["weights"].contains("color"));
  EXPECT_EQ(json["provenance"]["format"], "hybridcat-knowledge");
  // The table says which vectors went together: the basket's category holds red and green
  // apples, two colors with one shape.
  const Output table = run("kb --kb " + kb + " show");
  ASSERT_EQ(table.exit_code, 0);
  EXPECT_NE(table.out.find("together"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("1+1 "), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("2+1 "), std::string::npos) << table.out;

  // export -> import into a new store -> export gives the same text, but for when it was made.
  const std::string exported = (dir / "export.json").string();
  ASSERT_EQ(run("kb --kb " + kb + " export --json -o " + exported).exit_code, 0);
  const std::string copy = (dir / "copy.db").string();
  ASSERT_EQ(run("kb --kb " + copy + " import " + exported).exit_code, 0);
  const Output again = run("kb --kb " + copy + " export --json");
  std::ifstream in(exported);
  const std::string original((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
  auto without_time = [](const std::string& text) {
    auto parsed = nlohmann::json::parse(text);
    EXPECT_EQ(parsed["provenance"]["format"], "hybridcat-knowledge");
    EXPECT_FALSE(parsed["provenance"]["time"].get<std::string>().empty());
    parsed["provenance"].erase("time");
    return parsed.dump(2);
  };
  EXPECT_EQ(without_time(again.out), without_time(original));

  ASSERT_EQ(run("kb --kb " + kb + " graph -o " + (dir / "graph.svg").string()).exit_code, 0);
  std::ifstream svg(dir / "graph.svg");
  const std::string picture((std::istreambuf_iterator<char>(svg)),
                            std::istreambuf_iterator<char>());
  for (const char* node : {">s1<", "experience", "color", "shape"}) {
    EXPECT_NE(picture.find(node), std::string::npos) << node;
  }
  ASSERT_EQ(run("kb --kb " + kb + " graph -o " + (dir / "graph.png").string()).exit_code, 0);
  EXPECT_GT(std::filesystem::file_size(dir / "graph.png"), 1000u);

  const Output history = run("kb --kb " + kb + " history --json");
  const auto history_json = nlohmann::json::parse(history.out);
  EXPECT_EQ(history_json.at("episodes").size(), 100u);
  EXPECT_EQ(history_json.at("provenance").at("format"), "hybridcat-history");
  const Output replay = run("replay " + kb + " --set theta_mc=0.5");
  EXPECT_EQ(replay.exit_code, 0);
  EXPECT_NE(replay.out.find("replayed 100 episodes"), std::string::npos);
}

// A second task on the same objects gets a store of its own, from the first one's categories
// (docs/algorithm.md, D57), and the first store is not touched.
TEST(Cli, ASecondTaskStartsInANewStoreFromTheFirstOnesCategories) {
  const auto dir = scratch("new_task");
  const std::string kb = (dir / "kb.db").string();
  const std::string csv = (dir / "objects.csv").string();
  ASSERT_EQ(run("stream --seed 2 -o " + csv).exit_code, 0);
  ASSERT_EQ(run("session --quiet --kb " + kb + " --stream " + csv).exit_code, 0);
  auto knowledge = [](const std::string& store) {
    auto parsed = nlohmann::json::parse(run("kb --kb " + store + " show --json").out);
    parsed.erase("provenance");
    return parsed;
  };
  const auto first = knowledge(kb);

  const std::string task = (dir / "hand-over.db").string();
  const Output created = run("kb --kb " + kb + " new-task --actions hand-over,leave -o " + task);
  ASSERT_EQ(created.exit_code, 0);
  EXPECT_NE(created.out.find("from the 3 categories of " + kb + " (task main) after 100 episodes"),
            std::string::npos)
      << created.out;
  const auto second = knowledge(task);
  EXPECT_EQ(second["actions"], (nlohmann::json{"hand-over", "leave"}));
  EXPECT_EQ(second["episodes"], 0);
  EXPECT_EQ(second["step"], first["step"]);
  // Each combination of vectors a category of its own, none with an experience.
  std::size_t combinations = 0;
  for (const auto& category : first["categories"]) {
    combinations += std::max<std::size_t>(1, category["joints"].size());
  }
  EXPECT_EQ(second["categories"].size(), combinations);
  for (const auto& category : second["categories"]) EXPECT_TRUE(category["experiences"].empty());

  // The new task learns in its own store; the first one's knowledge is as it was.
  const std::string session = std::string(HYBRIDCAT_CLI) + " session --quiet --kb " + task;
  const auto learnt = hybridcat::test_support::captureCommand("printf '1,0,0,0,1,0\\n+\\n' | " +
                                                              session + " 2>/dev/null");
  ASSERT_EQ(learnt.exit_code, 0);
  EXPECT_NE(learnt.out.find("stored episode 1"), std::string::npos) << learnt.out;
  EXPECT_EQ(knowledge(kb), first);

  // A store is never overwritten, and bad actions or readings are named.
  EXPECT_EQ(run("kb --kb " + kb + " new-task --actions a,b -o " + task).exit_code, 4);
  const Output twice =
      runForErrors("kb --kb " + kb + " new-task --actions a,a -o " + (dir / "twice.db").string());
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_NE(twice.out.find("--actions"), std::string::npos) << twice.out;
  EXPECT_EQ(run("kb --kb " + kb + " new-task --actions a,b --categories none -o " +
                (dir / "none.db").string())
                .exit_code,
            2);
  EXPECT_FALSE(std::filesystem::exists(dir / "twice.db"));
  EXPECT_FALSE(std::filesystem::exists(dir / "none.db"));
}

// Several tasks in one file (docs/algorithm.md, D59): each learns, is shown, listed and
// replayed on its own, and what one learns never changes another's knowledge.
TEST(Cli, ASecondTaskInTheSameFileLearnsOnItsOwn) {
  const auto dir = scratch("tasks");
  const std::string kb = (dir / "kb.db").string();
  const std::string csv = (dir / "objects.csv").string();
  ASSERT_EQ(run("stream --seed 4 -o " + csv).exit_code, 0);
  ASSERT_EQ(run("session --quiet --kb " + kb + " --task sorting --stream " + csv).exit_code, 0);
  auto knowledge = [&kb](const std::string& task) {
    auto parsed =
        nlohmann::json::parse(run("kb --kb " + kb + " --task " + task + " show --json").out);
    parsed.erase("provenance");
    return parsed;
  };
  const auto sorting = knowledge("sorting");
  EXPECT_EQ(sorting["task"], "sorting");
  const Output added =
      run("kb --kb " + kb + " new-task --name hand-over --actions hand-over,leave");
  ASSERT_EQ(added.exit_code, 0) << added.out;
  EXPECT_NE(added.out.find("added task hand-over to " + kb), std::string::npos) << added.out;

  const std::string session =
      std::string(HYBRIDCAT_CLI) + " session --kb " + kb + " --task hand-over";
  const auto learnt = hybridcat::test_support::captureCommand(
      "printf '1,0,0,0,1,0\\n+\\n0,1,0,0,1,0\\nleave\\n' | " + session + " 2>&1");
  ASSERT_EQ(learnt.exit_code, 0) << learnt.out;
  EXPECT_NE(learnt.out.find("task hand-over (of 2; --task chooses)"), std::string::npos)
      << learnt.out;
  EXPECT_EQ(knowledge("sorting"), sorting);
  const auto hand_over = knowledge("hand-over");
  EXPECT_EQ(hand_over["episodes"], 2);
  EXPECT_EQ(hand_over["actions"], (nlohmann::json{"hand-over", "leave"}));

  const Output listed = run("kb --kb " + kb + " tasks");
  EXPECT_NE(listed.out.find("sorting    toy-box,fruit-basket,rubbish-bin       100"),
            std::string::npos)
      << listed.out;
  EXPECT_NE(listed.out.find("hand-over  hand-over,leave"), std::string::npos) << listed.out;
  const Output shown = run("kb --kb " + kb + " --task hand-over show");
  EXPECT_NE(shown.out.find(kb + ", task hand-over (of 2): 2 episodes"), std::string::npos)
      << shown.out;
  const Output replayed = run("replay " + kb + " --task hand-over");
  EXPECT_NE(replayed.out.find("replayed 2 episodes of " + kb + " (task hand-over)"),
            std::string::npos)
      << replayed.out;
  EXPECT_NE(replayed.out.find("0 decisions differ"), std::string::npos) << replayed.out;
  const Output history = run("kb --kb " + kb + " --task hand-over history --json");
  EXPECT_EQ(nlohmann::json::parse(history.out)["episodes"].size(), 2u);
  // kb tasks counts the learner's wrong choices where the input named the right action, as
  // the history shows them.
  const auto sorted = nlohmann::json::parse(run("kb --kb " + kb + " history --json").out);
  std::int64_t known = 0, wrong = 0;
  for (const auto& e : sorted["episodes"]) {
    if (!e.contains("correct_action")) continue;
    ++known;
    wrong += e["decision"]["action"] != e["correct_action"];
  }
  EXPECT_EQ(known, 100);
  const auto listed_json = nlohmann::json::parse(run("kb --kb " + kb + " tasks --json").out);
  EXPECT_EQ(listed_json["tasks"][0]["with_correct_action"], known);
  EXPECT_EQ(listed_json["tasks"][0]["wrong_actions"], wrong);
  EXPECT_EQ(listed_json["tasks"][1]["with_correct_action"], 1);  // "leave", the action named
  EXPECT_NE(listed.out.find(std::to_string(wrong) + " of 100"), std::string::npos) << listed.out;
  const std::string dot = (dir / "hand-over.dot").string();
  ASSERT_EQ(run("kb --kb " + kb + " --task hand-over graph -o " + dot).exit_code, 0);
  std::ifstream drawing(dot);
  const std::string drawn((std::istreambuf_iterator<char>(drawing)),
                          std::istreambuf_iterator<char>());
  EXPECT_NE(drawn.find("label=\"task hand-over\""), std::string::npos) << drawn;
  EXPECT_NE(drawn.find("hand-over: positive"), std::string::npos) << drawn;

  // While a session learns hand-over, another learns sorting in the same file; a second one
  // on hand-over is refused (exit 4).
  {
    const std::string cli = HYBRIDCAT_CLI;
    const std::string done = (dir / "done").string();
    const std::string script =
        "(while [ ! -e " + done + " ]; do sleep 0.05; done; printf '0,0,1,0,0,1\\nleave\\n') | " +
        cli + " session --quiet --kb " + kb + " --task hand-over > /dev/null 2>&1 & " +
        "for i in $(seq 400); do [ -e " + kb + "-writer-hand-over ] && break; sleep 0.05; done; " +
        cli + " session --quiet --kb " + kb + " --task sorting --stream " + csv +
        " > /dev/null 2>&1; a=$?; " + cli + " session --quiet --kb " + kb +
        " --task hand-over < /dev/null > /dev/null 2>&1; b=$?; touch " + done +
        "; wait; echo $a $b";
    const auto both = hybridcat::test_support::captureCommand(script);
    EXPECT_EQ(both.out, "0 4\n");
    EXPECT_EQ(knowledge("hand-over")["episodes"], 3);
    EXPECT_EQ(knowledge("sorting")["episodes"], 100);  // the stream's rows, each once
  }
  const auto hand_over_after = knowledge("hand-over");

  // A task the file does not hold is named with those it does, and nothing is created.
  const Output unknown = runForErrors("session --quiet --kb " + kb + " --task handover");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.out.find("holds no task 'handover' (its tasks: sorting, hand-over)"),
            std::string::npos)
      << unknown.out;
  EXPECT_EQ(runForErrors("kb --kb " + kb + " --task handover show").exit_code, 2);
  EXPECT_EQ(runForErrors("kb --kb " + kb + " new-task --name hand-over --actions a,b").exit_code,
            2);
  EXPECT_EQ(runForErrors("kb --kb " + kb + " new-task --actions a,b").exit_code, 2);
  EXPECT_EQ(nlohmann::json::parse(run("kb --kb " + kb + " tasks --json").out)["tasks"].size(), 2u);
  EXPECT_EQ(knowledge("hand-over"), hand_over_after);

  // A task from nothing beside them, and a task carried over to another file by its export.
  ASSERT_EQ(
      run("kb --kb " + kb + " new-task --name scratch --actions hand-over,leave --from-nothing")
          .exit_code,
      0);
  EXPECT_TRUE(knowledge("scratch")["categories"].empty());
  const std::string exported = (dir / "hand-over.json").string();
  ASSERT_EQ(run("kb --kb " + kb + " --task hand-over export -o " + exported).exit_code, 0);
  const std::string other = (dir / "other.db").string();
  ASSERT_EQ(run("session --quiet --kb " + other + " --stream " + csv).exit_code, 0);
  const Output imported = run("kb --kb " + other + " --task hand-over import " + exported);
  ASSERT_EQ(imported.exit_code, 0) << imported.out;
  EXPECT_NE(imported.out.find("added task hand-over to " + other), std::string::npos)
      << imported.out;
  auto carried =
      nlohmann::json::parse(run("kb --kb " + other + " --task hand-over show --json").out);
  EXPECT_EQ(carried["categories"], hand_over_after["categories"]);
  EXPECT_EQ(nlohmann::json::parse(run("kb --kb " + other + " show --json").out)["task"], "main");
}

TEST(Cli, HelpOnEverySubcommand) {
  for (const char* sub :
       {"sort", "stream", "sweep", "transfer", "params", "wcst", "session", "kb", "replay"}) {
    const Output result = run(std::string(sub) + " --help");
    EXPECT_EQ(result.exit_code, 0) << sub;
    EXPECT_NE(result.out.find("--"), std::string::npos) << sub;
  }
}

}  // namespace
