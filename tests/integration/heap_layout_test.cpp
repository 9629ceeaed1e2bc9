// Every example, run twice under different heap layouts: once as it comes,
// once without glibc's thread cache, with every allocation filled with a
// pattern (MALLOC_PERTURB_) and with a much longer output path (other
// allocation sizes and order). A
// read of uninitialised memory or any other dependence on the heap shows up
// as a difference in run.json; the two must be equal in full, the attacker's
// work counters included, timings aside.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "example_runs.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

namespace fs = std::filesystem;

class HeapLayout : public ::testing::TestWithParam<std::string> {};

TEST_P(HeapLayout, RunJsonDoesNotDependOnTheHeap) {
  const std::string example = GetParam();
  std::string name = example;
  std::replace(name.begin(), name.end(), '/', '-');
  const std::string dir = TempDir("heap-" + name);
  const std::string plain = dir + "/a";
  const std::string perturbed = dir + "/" + std::string(120, 'b') + "/" + std::string(90, 'c');
  const std::string config = ExamplePath(example);
  // The second run: no thread cache (so that small blocks go through the
  // arenas too), and every allocation filled with a pattern. Ipopt's
  // workspaces make the pattern 15-30× slower for the markets examples:
  // there, the thread cache is off and blocks from 64 KiB are mapped afresh.
  const bool ipopt = example.rfind("markets/", 0) == 0;
  const std::string layout = ipopt ? "GLIBC_TUNABLES=glibc.malloc.tcache_count=0:glibc.malloc.mmap_threshold=65536"
                                   : "GLIBC_TUNABLES=glibc.malloc.tcache_count=0 MALLOC_PERTURB_=165";
  const CommandResult a = RunGig("run " + config + " -o " + plain + " --quiet", "MALLOC_PERTURB_= GLIBC_TUNABLES=");
  const CommandResult b = RunGig("run " + config + " -o " + perturbed + " --quiet", layout);
  ASSERT_TRUE(a.status == 0 || a.status == 3) << a.output;
  ASSERT_EQ(b.status, a.status) << b.output;
  const Json ja = WithoutTimings(ReadRun(plain));
  const Json jb = WithoutTimings(ReadRun(perturbed));
  if (ja != jb) {
    const Json patch = Json::diff(ja, jb);
    FAIL() << example << ": run.json differs between heap layouts: " << patch.dump().substr(0, 2000);
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Examples, HeapLayout, ::testing::ValuesIn(RunExamples()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return ExampleTestName(info.param);
                         });

}  // namespace
}  // namespace gig::testing
