// `gig new KIND NAME [DIR]` on the command line: the files of each kind with
// every placeholder filled in, and untrusted names and folders refused with
// exit status 2 and nothing written. (Building and running the projects is
// tests/install/projects_setup.sh and templates_test.sh.)
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every entry under `dir`, relative, sorted.
std::vector<std::string> Tree(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    out.push_back(fs::relative(entry.path(), dir).string());
  std::sort(out.begin(), out.end());
  return out;
}

CommandResult New(const std::string& dir, const std::string& args) {
  // From `dir`, as a user would; no plugins of GIG_PLUGIN_PATH.
  const std::string cmd = "cd '" + dir + "' && GIG_PLUGIN_PATH= " + GigProgram() + " new " + args + " 2>&1";
  CommandResult r;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::array<char, 4096> buf;
  while (std::fgets(buf.data(), buf.size(), pipe.get())) r.output += buf.data();
  const int raw = pclose(pipe.release());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

TEST(GigNew, WritesEachKindWithEveryPlaceholderFilled) {
  const std::string dir = TempDir("new-kinds");
  const std::regex placeholder("@[A-Z_]+@");
  for (const std::string kind : {"attacker", "player", "solver", "concept", "game"}) {
    const std::string name = "my-" + kind;
    const CommandResult r = New(dir, kind + " " + name);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_THAT(r.output, HasSubstr("wrote the " + kind + " project " + name));
    const fs::path project = fs::path(dir) / name;
    const std::vector<std::string> files = Tree(project);
    for (const std::string expected :
         {"CMakeLists.txt", "README.md", "config.yaml", ".gitignore", "tests/conformance_test.cpp"})
      EXPECT_TRUE(std::count(files.begin(), files.end(), expected)) << kind << ": no " << expected;
    bool marked = false;
    for (const std::string& file : files) {
      EXPECT_FALSE(std::regex_search(file, placeholder)) << file;
      if (fs::is_directory(project / file)) continue;
      const std::string text = ReadFile(project / file);
      EXPECT_FALSE(std::regex_search(text, placeholder)) << kind << ": " << file;
      marked = marked || text.find("YOUR LOGIC") != std::string::npos;
    }
    EXPECT_TRUE(marked) << kind << ": no place marked for the user's logic";
    const std::string cmake = ReadFile(project / "CMakeLists.txt");
    EXPECT_THAT(cmake, HasSubstr("find_package(gig"));
    EXPECT_THAT(cmake, HasSubstr("gig_add_plugin(NAME " + name));
    EXPECT_THAT(ReadFile(project / "config.yaml"), HasSubstr(name));
    // The source file takes the name's C++ spelling.
    if (kind != "game") EXPECT_TRUE(fs::exists(project / "src" / ("my_" + kind + ".cpp"))) << kind;
  }
  // The game project holds two plugins: the game and its player.
  EXPECT_THAT(ReadFile(fs::path(dir) / "my-game/config.yaml"), HasSubstr("plugin: my-game-player"));
  fs::remove_all(dir);
}

TEST(GigNew, DefaultsToTheNameAsFolderAndTakesAnEmptyOne) {
  const std::string dir = TempDir("new-folders");
  fs::create_directories(fs::path(dir) / "empty");
  const CommandResult r = New(dir, "player drifter empty");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(fs::path(dir) / "empty/src/drifter.cpp"));
  const CommandResult nested = New(dir, "concept cautious empty/sub");  // a folder in an existing one
  ASSERT_EQ(nested.status, 0) << nested.output;
  EXPECT_TRUE(fs::exists(fs::path(dir) / "empty/sub/CMakeLists.txt"));
  // Nothing but the projects: no temporary folder left beside them.
  EXPECT_EQ(Tree(dir).size(), Tree(fs::path(dir) / "empty").size() + 1);
  for (const std::string& entry : Tree(dir)) EXPECT_THAT(entry, ::testing::Not(HasSubstr("gig-new"))) << entry;
  fs::remove_all(dir);
}

TEST(GigNew, RefusesAFolderThatIsNotEmptyAndLeavesItAlone) {
  const std::string dir = TempDir("new-taken");
  const fs::path taken = fs::path(dir) / "my-solver";
  fs::create_directories(taken);
  std::ofstream(taken / "CMakeLists.txt") << "mine\n";
  const CommandResult r = New(dir, "solver my-solver");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("exists and is not empty"));
  EXPECT_EQ(Tree(dir), std::vector<std::string>({"my-solver", "my-solver/CMakeLists.txt"}));
  EXPECT_EQ(ReadFile(taken / "CMakeLists.txt"), "mine\n");

  std::ofstream(fs::path(dir) / "file") << "x";
  EXPECT_EQ(New(dir, "solver other file").status, 2);
  EXPECT_EQ(ReadFile(fs::path(dir) / "file"), "x");
  const CommandResult missing = New(dir, "solver other no/such/parent");
  EXPECT_EQ(missing.status, 2) << missing.output;
  EXPECT_THAT(missing.output, HasSubstr("does not exist"));
  EXPECT_EQ(Tree(dir).size(), 3u);
  fs::remove_all(dir);
}

TEST(GigNew, RefusesNamesThatAreNotSafeIdentifiers) {
  const std::string dir = TempDir("new-names");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"''", "empty"},
      {"../evil", "only lowercase letters"},
      {"a/b", "only lowercase letters"},
      {"..", "only lowercase letters"},
      {"'a b'", "only lowercase letters"},
      {"Attacker", "only lowercase letters"},
      {"'x;rm'", "only lowercase letters"},
      {"'x@NAME@'", "only lowercase letters"},
      {"2fast", "start with a lowercase letter"},
      {"-x", "unknown option"},
      {"trailing-", "end with a letter or a digit"},
      {"a--b", "two separators"},
      {"class", "C++ keyword"},
      {"and-eq", "C++ keyword"},  // and_eq, once spelt for C++
      {"install", "CMake"},
      {"std", "reserves"},
      {"gig-jammer", "starts with 'gig'"},
      {std::string(41, 'a'), "more than 40"},
  };
  for (const auto& [name, why] : cases) {
    const CommandResult r = New(dir, "attacker " + name);
    EXPECT_EQ(r.status, 2) << name << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr(why)) << name;
  }
  EXPECT_EQ(New(dir, "attacker " + std::string(40, 'a')).status, 0);  // the longest allowed
  EXPECT_EQ(Tree(dir).size(), Tree(fs::path(dir) / std::string(40, 'a')).size() + 1);
  fs::remove_all(dir);
}

TEST(GigNew, RefusesAKindItHasNoTemplateOfAndANameGigKnows) {
  const std::string dir = TempDir("new-known");
  const CommandResult kind = New(dir, "weight my-weight");
  EXPECT_EQ(kind.status, 2) << kind.output;
  EXPECT_THAT(kind.output, HasSubstr("kinds: attacker, concept, game, player, solver"));
  const CommandResult builtin = New(dir, "solver csdp");
  EXPECT_EQ(builtin.status, 2) << builtin.output;
  EXPECT_THAT(builtin.output, HasSubstr("a plugin named 'csdp' exists already"));
  // A game's player is NAME-player: taken names are refused for it too.
  const CommandResult player = New(dir, "game mas");
  EXPECT_EQ(player.status, 2) << player.output;
  EXPECT_EQ(New(dir, "attacker").status, 2);
  EXPECT_TRUE(Tree(dir).empty());
  const CommandResult help = New(dir, "--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_THAT(help.output, HasSubstr("gig new attacker|concept|game|player|solver NAME [DIR]"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gig::testing
