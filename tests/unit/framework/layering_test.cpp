// The arrows between the tree's parts point one way: games and attackers
// use the framework (libgig), never a solver plugin. A game that included a
// solver plugin's header, or linked one of its libraries, would build only
// beside that plugin, and a change to a solver could break a game.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace GIG_TEST_LOCAL {

namespace fs = std::filesystem;

const fs::path kSource = GIG_SOURCE_DIR;

std::vector<fs::path> FilesUnder(const fs::path& dir, const std::set<std::string>& extensions) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file() && extensions.count(entry.path().extension().string()))
      files.push_back(entry.path());
  return files;
}

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The file names of the headers under plugins/solvers, less any that a
// game or attacker folder has a file of the same name of.
std::set<std::string> SolverHeaders() {
  std::set<std::string> names;
  for (const fs::path& h : FilesUnder(kSource / "plugins/solvers", {".h"}))
    names.insert(h.filename().string());
  for (const char* part : {"games", "attackers", "events"})
    for (const fs::path& own : FilesUnder(kSource / part, {".h"})) names.erase(own.filename().string());
  return names;
}

TEST(Layering, NoGameOrAttackerIncludesASolverPluginsHeader) {
  const std::set<std::string> solver_headers = SolverHeaders();
  ASSERT_TRUE(solver_headers.count("block_form.h"));  // the scan sees the solvers
  const std::regex include(R"(#\s*include\s*[<"]([^>"]+)[>"])");
  for (const char* part : {"games", "attackers", "events"})
    for (const fs::path& file : FilesUnder(kSource / part, {".h", ".cpp"})) {
      const std::string text = Read(file);
      for (std::sregex_iterator it(text.begin(), text.end(), include), end; it != end; ++it) {
        const std::string name = fs::path((*it)[1].str()).filename().string();
        EXPECT_FALSE(solver_headers.count(name))
            << fs::relative(file, kSource) << " includes " << (*it)[1].str()
            << ", a solver plugin's header (plugins/solvers)";
      }
    }
}

TEST(Layering, NoGameOrAttackerLinksASolverPluginsLibrary) {
  // The targets plugins/solvers defines: its libraries and its plugins.
  std::set<std::string> targets;
  const std::regex defined(R"((add_library|gig_add_plugin)\s*\(\s*(NAME\s+)?([A-Za-z0-9_]+))");
  for (const fs::path& file : FilesUnder(kSource / "plugins/solvers", {".txt"})) {
    const std::string text = Read(file);
    for (std::sregex_iterator it(text.begin(), text.end(), defined), end; it != end; ++it)
      targets.insert((*it)[3].str());
  }
  ASSERT_TRUE(targets.count("gig_block_form"));
  ASSERT_TRUE(targets.count("gig_csdp"));
  for (const char* part : {"games", "attackers", "events"})
    for (const fs::path& file : FilesUnder(kSource / part, {".txt"})) {
      const std::string text = Read(file);
      for (const std::string& target : targets)
        EXPECT_FALSE(std::regex_search(text, std::regex("\\b" + target + "\\b")))
            << fs::relative(file, kSource) << " names " << target << ", a solver plugin's target";
    }
}

}  // namespace
