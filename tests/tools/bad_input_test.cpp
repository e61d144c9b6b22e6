// Bad input through the tool as a user meets it: each kind gets a message naming the input and
// what is wrong, the README's exit code, and leaves a knowledge file byte-identical.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_process.h"

namespace {

namespace fs = std::filesystem;
using hybridcat::test_support::CliOutput;
using hybridcat::test_support::runCli;
using hybridcat::test_support::runCliForErrors;

fs::path scratch(const std::string& name) {
  return hybridcat::test_support::scratchDirectory("hybridcat_bad_input_test_", name);
}

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

void write(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

void expectRefusal(const std::string& arguments, int exit_code, const std::string& message) {
  const CliOutput result = runCliForErrors(arguments);
  EXPECT_EQ(result.exit_code, exit_code) << arguments << ": " << result.out;
  EXPECT_NE(result.out.find(message), std::string::npos) << arguments << ": " << result.out;
}

// A store with a few episodes, made by a session on a stream.
fs::path storeIn(const fs::path& dir) {
  const fs::path stream = dir / "stream.csv";
  write(stream, "x_p,x_q,correct_action\n1,0,a\n0,1,b\n1,0,a\n");
  const fs::path kb = dir / "kb.db";
  const CliOutput made =
      runCliForErrors("session --kb " + kb.string() + " --stream " + stream.string());
  EXPECT_EQ(made.exit_code, 0) << made.out;
  return kb;
}

TEST(BadInput, AMissingFileIsAnInputThatCannotBeReadNotABadOption) {
  const auto dir = scratch("missing");
  expectRefusal("sort --stream " + (dir / "none.csv").string(), 4,
                "--stream: " + (dir / "none.csv").string() + ": no such file");
  expectRefusal(
      "session --kb " + (dir / "kb.db").string() + " --watch " + (dir / "no-folder").string(), 4,
      "--watch: " + (dir / "no-folder").string() + ": no such folder");
  EXPECT_FALSE(fs::exists(dir / "kb.db"));  // nothing created for a command refused
  expectRefusal("kb --kb " + (dir / "kb.db").string() + " import " + (dir / "none.json").string(),
                4, "no such file");
  expectRefusal("replay " + (dir / "none.db").string(), 4, "no such file");
}

TEST(BadInput, ACameraThatCannotOpenCreatesNoStore) {
  const auto dir = scratch("camera");
  // OpenCV's camera back ends (GStreamer, libusb) keep allocations for the life of the
  // process, which the leak checker of a sanitized build would report as hybridcat's.
  const CliOutput result = hybridcat::test_support::captureCommand(
      "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 " + std::string(HYBRIDCAT_CLI) +
      " session --kb " + (dir / "kb.db").string() + " --camera 97 2>&1 >/dev/null");
  EXPECT_EQ(result.exit_code, 4) << result.out;
  EXPECT_NE(result.out.find("camera 97: cannot open"), std::string::npos) << result.out;
  EXPECT_FALSE(fs::exists(dir / "kb.db"));
}

TEST(BadInput, AFolderNamedAsAKnowledgeFileIsSaidToBeOne) {
  const auto dir = scratch("folder");
  expectRefusal("kb --kb " + dir.string() + " show", 4, "is a folder, not a knowledge file");
  expectRefusal("session --kb " + dir.string() + " --stream " + dir.string(), 4,
                "is a folder, not a file");
}

TEST(BadInput, StreamFilesFromSpreadsheetsAndBinaryFiles) {
  const auto dir = scratch("streams");
  write(dir / "bom.csv", "\xEF\xBB\xBFx_p,x_q,correct_action\n\"1\",0,a\n0,1,b\n");
  EXPECT_EQ(runCliForErrors("sort --stream " + (dir / "bom.csv").string()).exit_code, 0);
  write(dir / "nul.csv", std::string("x_p,x_q,correct_action\n1,0\0,a\n", 30));
  expectRefusal("sort --stream " + (dir / "nul.csv").string(), 3,
                "nul.csv:2: holds a NUL byte: not a text file");
  write(dir / "range.csv", "x_p,x_q,correct_action\n1.5,0,a\n");
  expectRefusal("sort --stream " + (dir / "range.csv").string(), 3,
                "range.csv:2: column 1 (x_p): 1.5 is outside [0, 1]");
}

TEST(BadInput, AFailedWriteIsAnErrorWithExitFour) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  expectRefusal("stream -o /dev/full", 4, "/dev/full: cannot write");
  const CliOutput to_stdout = hybridcat::test_support::captureCommand(std::string(HYBRIDCAT_CLI) +
                                                                      " stream 2>&1 >/dev/full");
  EXPECT_EQ(to_stdout.exit_code, 4);
  EXPECT_NE(to_stdout.out.find("standard output: cannot write"), std::string::npos)
      << to_stdout.out;
}

TEST(BadInput, NoCommandWritesOverItsOwnKnowledgeFile) {
  const auto dir = scratch("own");
  const fs::path kb = storeIn(dir);
  const std::string before = readBytes(kb);
  expectRefusal("kb --kb " + kb.string() + " export -o " + kb.string(), 2,
                "is the knowledge store itself");
  EXPECT_EQ(readBytes(kb), before);
}

TEST(BadInput, ImportsThatAreNotKnowledgeLeaveTheStoreUntouched) {
  const auto dir = scratch("import");
  const fs::path kb = storeIn(dir);
  const std::string before = readBytes(kb);
  const fs::path exported = dir / "export.json";
  ASSERT_EQ(runCliForErrors("kb --kb " + kb.string() + " export -o " + exported.string()).exit_code,
            0);
  std::string text = readBytes(exported);
  const auto at = text.find("\"step\": ");
  ASSERT_NE(at, std::string::npos);
  const auto end = text.find(',', at);
  write(dir / "negative.json", text.substr(0, at) + "\"step\": -5" + text.substr(end));
  expectRefusal("kb --kb " + kb.string() + " import " + (dir / "negative.json").string(), 3,
                "step is -5, not a whole number >= 0");
  write(dir / "huge.json", text.substr(0, at) + "\"step\": 1e999" + text.substr(end));
  expectRefusal("kb --kb " + kb.string() + " import " + (dir / "huge.json").string(), 3,
                "not valid JSON");
  // An id counter no run of this length can reach would size a table of 412 GB.
  const auto id_at = text.find("\"next_id\": ");
  ASSERT_NE(id_at, std::string::npos);
  const auto id_end = text.find(',', id_at);
  write(dir / "ids.json", text.substr(0, id_at) + "\"next_id\": 51539607552" + text.substr(id_end));
  expectRefusal("kb --kb " + kb.string() + " import " + (dir / "ids.json").string(), 3,
                "next_id 51539607552 is more than two categories per object perceived (step 3)");
  EXPECT_EQ(readBytes(kb), before);
}

TEST(BadInput, CountsBeyondWhatMemoryHoldsAreRefusedWithTheReason) {
  // The tables summarise as they go; what lists every run or test keeps them.
  expectRefusal("wcst --seeds 100000000 --json", 2,
                "--seeds 100000000: at most 2000000 tests listed by --json or --csv in one run, "
                "since each is kept");
  expectRefusal("sort --permutations 100000000 --csv", 2,
                "--permutations 100000000: at most 50000 orders listed by --json, --csv or "
                "--runs in one run");
}

TEST(BadInput, SeedsBeyond64BitsAreRefusedNotClamped) {
  // 2^64 would otherwise run as 2^64 - 1: another run than the one asked for.
  expectRefusal("sort --seed 18446744073709551616", 2,
                "--seed: '18446744073709551616' is beyond the largest 64-bit value");
  expectRefusal("wcst --first-seed 99999999999999999999", 2,
                "--first-seed: '99999999999999999999'");
  expectRefusal("sort --seed -1", 2, "--seed: '-1' is not a whole number");
  const CliOutput largest = runCli("sort --seed 18446744073709551615 --permutations 1");
  EXPECT_EQ(largest.exit_code, 0) << largest.out;
  EXPECT_NE(largest.out.find("seed 18446744073709551615"), std::string::npos) << largest.out;
}

}  // namespace
