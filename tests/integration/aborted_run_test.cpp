// A run that breaks part way keeps what it recorded: run.json and steps.csv
// are written with status "aborted" and every step up to the failure.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

TEST(AbortedRun, KeepsEveryStepRecordedBeforeThePlayerThrew) {
  Registry registry;
  registry.Discover();
  registry.LoadLibrary(std::string(GIG_TEST_PLUGIN_DIR) + "/libgig-test-failing-player.so");
  Document doc = LoadDocumentFile(ExamplePath("paper/case1.yaml"));
  // P2 (period 4) is replaced by a player that throws on its second update,
  // i.e. at step 8.
  doc.root["game"]["players"][1] =
      YAML::Load("{name: P2, plugin: test-failing-player, period: 4, fail_at_call: 2}");
  const std::string out = TempDir("aborted") + "/out";
  RunOptions options;
  options.output_dir = out;
  try {
    RunDocument(registry, doc, options);
    ADD_FAILURE() << "the run did not fail";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("test player failed on purpose"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("8 steps recorded so far are in " + out + "/run.json"),
              std::string::npos)
        << e.what();
  }

  ASSERT_TRUE(std::filesystem::exists(out + "/run.json"));
  std::ifstream in(out + "/run.json");
  const Json run = Json::parse(in);
  EXPECT_EQ(run["status"], "aborted");
  ASSERT_EQ(run["steps"].size(), 8u);  // steps 0..7
  EXPECT_EQ(run["steps"].back()["step"], 7);
  EXPECT_EQ(run["summary"]["steps"], 7);
  // P1 kept moving until then.
  EXPECT_NE(run["steps"][7]["positions"][0], run["steps"][0]["positions"][0]);
  std::ifstream csv(out + "/steps.csv");
  const std::string text(std::istreambuf_iterator<char>(csv), {});
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 9);  // header + 8 steps
}

}  // namespace
}  // namespace gig::testing
