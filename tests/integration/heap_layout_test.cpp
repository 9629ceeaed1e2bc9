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
#include <fstream>
#include <string>
#include <vector>

#include "gig/config.h"
#include "run_helpers.h"

namespace gig::testing {
namespace {

namespace fs = std::filesystem;

// The run configs among the examples: the paper's cases, N layers, markets,
// finite games (sweep files and the out-of-tree configs, which need plugins
// built elsewhere, are not run configs of this tree).
std::vector<std::string> RunExamples() {
  std::vector<std::string> out;
  for (const char* folder : {"paper", "n_layer", "markets", "finite"})
    for (const auto& e : fs::directory_iterator(ExamplePath(folder)))
      if (e.path().extension() == ".yaml")
        out.push_back(std::string(folder) + "/" + e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// run.json without what is allowed to differ between two runs: times (keys
// ending in "seconds") and the steps table's checksum (the table holds the
// solve times). run.json does not record its output folder.
Json WithoutTimings(Json j) {
  if (j.is_object()) {
    Json out = Json::object();
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string& key = it.key();
      const bool timing = key.size() >= 7 && key.compare(key.size() - 7, 7, "seconds") == 0;
      if (timing || key == "steps_csv") continue;
      out[key] = WithoutTimings(it.value());
    }
    return out;
  }
  if (j.is_array())
    for (auto& e : j) e = WithoutTimings(e);
  return j;
}

Json ReadRun(const std::string& dir) {
  std::ifstream in(dir + "/run.json");
  return Json::parse(in);
}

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
                           std::string n = info.param;
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace gig::testing
