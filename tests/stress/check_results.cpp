// Checks result folders after a stress run: each holds nothing, or a
// run.json that parses as a gig run result with the steps.csv it was written
// with; and no temporary file. Prints one line per bad folder; exit status
// 0 when all are good, 1 otherwise.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "gig/result_pair.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  int bad = 0, pairs = 0, empty = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string dir = argv[i];
    std::string problem;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      if (name.find(".tmp") != std::string::npos) problem += " temporary file " + name + ";";
    }
    const bool run = fs::exists(dir + "/run.json"), table = fs::exists(dir + "/steps.csv");
    if (run) {
      std::ifstream in(dir + "/run.json", std::ios::binary);
      std::ostringstream text;
      text << in.rdbuf();
      const gig::Json doc = gig::Json::parse(text.str(), nullptr, false);
      if (!doc.is_object() || doc.value("format", "") != "gig-run" || !doc.contains("steps"))
        problem += " run.json is no gig run result;";
      if (!table) problem += " run.json without steps.csv;";
      if (const auto p = gig::ResultPairProblem(dir + "/run.json", text.str())) problem += " " + *p + ";";
    } else if (table) {
      problem += " steps.csv without run.json;";
    }
    if (!problem.empty()) {
      std::cout << dir << ":" << problem << "\n";
      ++bad;
    } else {
      ++(run ? pairs : empty);
    }
  }
  std::cout << "folders: " << argc - 1 << ", with one whole result: " << pairs << ", with none: " << empty
            << ", bad: " << bad << "\n";
  return bad == 0 ? 0 : 1;
}
