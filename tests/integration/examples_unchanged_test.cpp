// Every example that existed before games could be nested gives the same
// run.json as it did then. tests/baselines/examples_run_json.txt holds, per
// example, the digest of its run.json as written by gig at that commit (the
// commit is named in the file); this test runs each example with this build
// and compares. Timings, the format number and the plugins' library paths
// (which name the build folder) are left out of the digest.
//
// To record the digests with another build's gig (only when a change of
// results is intended and documented):
//   GIG_TEST_GIG=<that build>/bin/gig GIG_RECORD_EXAMPLES=<file> \
//     gig_integration_tests --gtest_filter='Examples/Unchanged*'
// then keep the file's header line naming the commit.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "example_runs.h"
#include "gig/fnv1a.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

std::string BaselinePath() {
  return std::string(GIG_SOURCE_DIR) + "/tests/baselines/examples_run_json.txt";
}

// "<example> <digest>" lines; lines starting with '#' are comments.
std::map<std::string, std::string> ReadBaseline() {
  std::map<std::string, std::string> out;
  std::ifstream in(BaselinePath());
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string example, digest;
    fields >> example >> digest;
    out[example] = digest;
  }
  return out;
}

// What the digest covers: run.json as two builds of the same results write it.
Json Comparable(Json run) {
  run = WithoutTimings(std::move(run));
  run.erase("format_version");
  if (run.contains("plugins") && run["plugins"].is_array())
    for (Json& p : run["plugins"]) p.erase("library");
  return run;
}

class Unchanged : public ::testing::TestWithParam<std::string> {};

TEST_P(Unchanged, RunJsonIsAsBeforeGamesCouldBeNested) {
  // The digests are of a release build's results; a sanitizer build is
  // optimised otherwise (-O1), and its last digits may differ.
  if (std::string(GIG_TEST_SANITIZE) != "")
    GTEST_SKIP() << "the baseline is a release build's; this build has GIG_SANITIZE=" << GIG_TEST_SANITIZE;
  const std::string example = GetParam();
  const std::string dir = TempDir("unchanged-" + ExampleTestName(example));
  const CommandResult r = RunGig("run " + ExamplePath(example) + " -o " + dir + "/out --quiet");
  ASSERT_TRUE(r.status == 0 || r.status == 3) << r.output;
  const std::string digest = Fnv1a64Hex(Comparable(ReadRun(dir + "/out")).dump());
  std::filesystem::remove_all(dir);
  if (const char* record = std::getenv("GIG_RECORD_EXAMPLES"); record && *record) {
    std::ofstream(record, std::ios::app) << example << " " << digest << "\n";
    return;
  }
  const std::map<std::string, std::string> baseline = ReadBaseline();
  const auto it = baseline.find(example);
  if (it == baseline.end())
    GTEST_SKIP() << example << " is newer than the baseline (" << BaselinePath() << ")";
  EXPECT_EQ(digest, it->second) << example << ": run.json differs from the one recorded in "
                                << BaselinePath();
}

INSTANTIATE_TEST_SUITE_P(Examples, Unchanged, ::testing::ValuesIn(RunExamples()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return ExampleTestName(info.param);
                         });

}  // namespace
}  // namespace gig::testing
