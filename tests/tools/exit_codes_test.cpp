// The README's exit codes, command by command: every command meets a bad option (2), malformed
// input (3), a file that cannot be read or written (4) and a newer format (5) where it reads
// one, says which input is wrong, and leaves no file behind for a refused step.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_process.h"

namespace {

namespace fs = std::filesystem;
using hybridcat::test_support::CliOutput;
using hybridcat::test_support::runCliForErrors;

struct Case {
  std::string command;  // arguments after `hybridcat`; {dir} is the case's scratch folder
  int exit_code;        // as README.md's table says
  std::string message;  // a fragment naming the input and what is wrong
};

std::string expand(std::string text, const fs::path& dir) {
  for (std::size_t at = text.find("{dir}"); at != std::string::npos; at = text.find("{dir}")) {
    text.replace(at, 5, dir.string());
  }
  return text;
}

const std::vector<Case>& cases() {
  static const std::vector<Case> all{
      // sort
      {"sort --set theta_mc=5", 2, "theta_mc = 5 is outside [-1, 1]"},
      {"sort --stream {dir}/bad.csv", 3, "bad.csv:2: column 2 (x_q): 'zz' is not a number"},
      {"sort --stream {dir}/missing.csv", 4, "missing.csv: no such file"},
      // stream
      {"stream --variant nope", 2, "unknown variant 'nope'"},
      {"stream -o /dev/full", 4, "/dev/full: cannot write"},
      // sweep: a folder that cannot be made is said before the sweep runs
      {"sweep --out {dir}/out --variants nope", 2, "unknown variant 'nope'"},
      {"sweep --out /dev/full/x --variants exact", 4, "/dev/full/x: cannot create"},
      // wcst
      {"wcst --protocol nope", 2, "unknown protocol 'nope'"},
      {"wcst --plot /dev/full/x --seeds 1000", 4, "/dev/full/x: cannot create"},
      // params
      {"params --nope", 2, "--nope"},
      // classify
      {"classify {dir}/photo.png", 3, "photo.png: not a PNG, JPEG, BMP, TIFF, WebP or PNM image"},
      {"classify {dir}/missing.png", 4, "missing.png: no such image file"},
      // render and train
      {"render --out {dir}/renders --count 1 --palette nope", 2, "nope"},
      {"render --out /dev/full/x --count 1", 4, "/dev/full/x: cannot create"},
      {"train --out {dir}/models --scenes 2", 2, "--scenes: Value 2 not in range"},
      {"train --out /dev/full/x --scenes 16", 4, "/dev/full/x: cannot create"},
      // perception-eval
      {"perception-eval --mode nope", 2, "unknown segmentation mode 'nope'"},
      {"perception-eval --labels {dir}/missing.csv", 4, "missing.csv: cannot open the labels file"},
      // kb
      {"kb --kb {dir}/missing.db show", 4, "missing.db: no such file"},
      {"kb --kb {dir}/broken_import.db import {dir}/broken.json", 3, "broken.json: not valid JSON"},
      {"kb --kb {dir}/newer_import.db import {dir}/newer.json", 5,
       "newer.json: knowledge file version 9 is newer than this hybridcat reads"},
      {"kb --kb {dir}/damaged.db show", 3, "damaged.db: not a hybridcat store or damaged"},
      // replay
      {"replay {dir}/missing.db", 4, "missing.db: no such file"},
      // session
      {"session --kb {dir}/s1.db --set theta_mc=7 --stream {dir}/good.csv", 2,
       "theta_mc = 7 is outside [-1, 1]"},
      {"session --kb {dir}/s2.db --stream {dir}/bad.csv", 3, "bad.csv:2: column 2 (x_q)"},
      {"session --kb {dir}/s3.db --stream {dir}/missing.csv", 4, "missing.csv: no such file"},
      // serve: refused before any server starts
      {"serve --kb {dir}/sv.db --port 99999", 2, "--port: Value 99999 not in range"},
      {"serve --kb /dev/full/x.db --port 0", 4, "/dev/full/x.db: cannot create"},
  };
  return all;
}

TEST(ExitCodes, EveryCommandGivesTheReadmesCodeAndNamesTheInput) {
  const fs::path dir = hybridcat::test_support::scratchDirectory("hybridcat_exit_codes_", "all");
  std::ofstream(dir / "bad.csv") << "x_p,x_q,correct_action\n1,zz,a\n";
  std::ofstream(dir / "good.csv") << "x_p,x_q,correct_action\n1,0,a\n";
  std::ofstream(dir / "photo.png") << "not a picture";
  std::ofstream(dir / "broken.json") << R"({"format": "hybridcat-knowledge")";
  std::ofstream(dir / "newer.json") << R"({"format": "hybridcat-knowledge", "version": 9})";
  std::ofstream(dir / "damaged.db") << std::string(4096, 'x');
  const auto before = [&] {
    std::vector<fs::path> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path());
    return names;
  }();
  for (const Case& c : cases()) {
    const std::string command = expand(c.command, dir);
    const CliOutput result = runCliForErrors(command);
    EXPECT_EQ(result.exit_code, c.exit_code) << command << "\n" << result.out;
    EXPECT_NE(result.out.find(expand(c.message, dir)), std::string::npos) << command << "\n"
                                                                          << result.out;
  }
  // No refused command left a store, a folder or a file behind.
  std::vector<fs::path> after;
  for (const auto& entry : fs::directory_iterator(dir)) after.push_back(entry.path());
  std::sort(after.begin(), after.end());
  auto expected = before;
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(after, expected);
}

}  // namespace
