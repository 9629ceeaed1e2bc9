// A network too large for the memory is refused at composition with the
// estimate (docs/reliability.md, "Memory"): exit 2, the key, the estimate and
// the limit named, nothing written; --max-memory and GIG_MAX_MEMORY set the
// limit, and a bad size is a located error.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// One layer of `robots` robots on a grid 1 apart, with these links.
std::string GridNetwork(const std::string& dir, int robots, const std::string& links) {
  const std::string path = dir + "/net.yaml";
  std::ofstream out(path);
  out << "model:\n  game: mas-connectivity\n  weight: {plugin: exponential-decay}\n"
         "  layers:\n    - name: ugv\n      altitude: 0\n      min_distance: 0.5\n"
         "      links: " << links << "\n      robots: [";
  const int side = 1000;
  for (int k = 0; k < robots; ++k) out << (k ? ", " : "") << "[" << k % side << ", " << k / side << "]";
  out << "]\n  cross_layer: {links: none, min_distance: 0.5}\n"
         "game:\n  concept: nash\n  schedule: {max_steps: 1}\n  players:\n"
         "    - {name: op, plugin: mas-operator, controls: [ugv],\n"
         "       anticipates: {concept: stackelberg, follower: {plugin: jamming-exact, budget: 1}}}\n";
  return path;
}

TEST(MemoryLimit, ACompleteNetworkTooLargeIsRefusedAtTheModelBeforeItsLinksAreMade) {
  const std::string dir = TempDir("gig-memory-model");
  // 30,000 robots, complete: 4.5·10⁸ links, about 84 GiB for the model alone.
  const std::string config = GridNetwork(dir, 30000, "complete");
  const CommandResult r = RunGig("run " + config + " --max-memory 16G -q -o " + dir + "/out");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(Has(r.output, "net.yaml:")) << r.output;
  EXPECT_TRUE(Has(r.output, "model.layers: this run would need about")) << r.output;
  EXPECT_TRUE(Has(r.output, "for the model's 4.5e+08 links")) << r.output;
  EXPECT_TRUE(Has(r.output, "more than the limit of 16.0 GiB (--max-memory 16G)")) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/run.json"));
  std::filesystem::remove_all(dir);
}

// 20,000 robots in a path: the model is small, the operator's dense
// 20000×20000 SDP blocks are not.
std::string PathNetwork(const std::string& dir) {
  std::string path_links = "[";
  for (int k = 1; k < 20000; ++k) path_links += (k > 1 ? ", [" : "[") + std::to_string(k) + ", " + std::to_string(k + 1) + "]";
  path_links += "]";
  return GridNetwork(dir, 20000, path_links);
}

TEST(MemoryLimit, AnOperatorWhoseBlocksAreTooLargeIsRefusedAtComposition) {
  const std::string dir = TempDir("gig-memory-blocks");
  // Its own program: 2 blocks, each with 40,001 sparse coefficients of
  // 20,000 columns, and the builder's L(w): about 18 GiB.
  const CommandResult r = RunGig("run " + PathNetwork(dir) + " --max-memory 16G -q -o " + dir + "/out");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(Has(r.output, "game.players[0].controls: this run would need about")) << r.output;
  EXPECT_TRUE(Has(r.output, "for its program at the first scenario round (2 blocks of 20000×20000")) << r.output;
  EXPECT_TRUE(Has(r.output, "--max-memory SIZE")) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/run.json"));
  std::filesystem::remove_all(dir);
}

TEST(MemoryLimit, TheSolversCopiesOfTheBlocksAreRefusedAtTheModelAsTheSolverPlansThem) {
  const std::string dir = TempDir("gig-memory-solver");
  // The program fits in 64 GiB; CSDP's working copies of its blocks (more
  // than ten dense 20000×20000 matrices per block) do not.
  const CommandResult r =
      RunGig("run " + PathNetwork(dir) + " --set solver.plugin=csdp --max-memory 64G -q -o " + dir + "/out");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(Has(r.output, "model: this run would need about")) << r.output;
  EXPECT_TRUE(Has(r.output, "for CSDP's working copies of 2 blocks of 20000×20000")) << r.output;
  EXPECT_TRUE(Has(r.output, "(the solver of player 'op')")) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/run.json"));
  std::filesystem::remove_all(dir);
}

TEST(MemoryLimit, TheLimitComesFromTheOptionThenTheEnvironment) {
  const std::string dir = TempDir("gig-memory-limit");
  const std::string run = "run --set game.schedule.max_steps=1 -q -o " + dir;
  // Case 1 needs a few KiB: 1K is too little, from either source.
  CommandResult r = RunGig(run + "/a --max-memory 1K");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(Has(r.output, "(--max-memory 1K)")) << r.output;
  r = RunGig(run + "/b", "GIG_MAX_MEMORY=1K");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(Has(r.output, "(GIG_MAX_MEMORY)")) << r.output;
  // The option overrides the environment; none lifts the limit.
  r = RunGig(run + "/c --max-memory none", "GIG_MAX_MEMORY=1K");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir + "/c/run.json"));
  std::filesystem::remove_all(dir);
}

TEST(MemoryLimit, ASizeThatIsNoSizeIsExit2NamingWhereItCameFrom) {
  const std::string dir = TempDir("gig-memory-bad");
  CommandResult r = RunGig("run --max-memory lots -q -o " + dir + "/a");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(Has(r.output, "gig run: --max-memory: expected a size such as 8G")) << r.output;
  r = RunGig("run -q -o " + dir + "/b", "GIG_MAX_MEMORY=-3G");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(Has(r.output, "GIG_MAX_MEMORY: expected a size such as 8G")) << r.output;
  r = RunGig("sweep " + dir + "/none.yaml -o " + dir + "/s --max-memory 0");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(Has(r.output, "gig sweep: --max-memory: expected a size")) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/a/run.json"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/b/run.json"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gig::testing
