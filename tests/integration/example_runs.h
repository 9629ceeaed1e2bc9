// The run configs among the examples and run.json as two runs of one of
// them may compare it: shared by the heap-layout and the unchanged-examples
// tests.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "gig/config.h"
#include "run_helpers.h"

namespace gig::testing {

// The run configs among the examples: the paper's cases, N layers, markets,
// finite games (sweep files and the out-of-tree configs, which need plugins
// built elsewhere, are not run configs of this tree).
inline std::vector<std::string> RunExamples(
    const std::vector<std::string>& folders = {"paper", "n_layer", "markets", "finite"}) {
  std::vector<std::string> out;
  for (const std::string& folder : folders)
    for (const auto& e : std::filesystem::directory_iterator(ExamplePath(folder)))
      if (e.path().extension() == ".yaml") out.push_back(folder + "/" + e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// run.json without what is allowed to differ between two runs: times (keys
// ending in "seconds") and the steps table's checksum (the table holds the
// solve times). run.json does not record its output folder.
inline Json WithoutTimings(Json j) {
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

inline Json ReadRun(const std::string& dir) {
  std::ifstream in(dir + "/run.json");
  return Json::parse(in);
}

// A test name from an example's path ("paper/case1.yaml" -> "paper_case1_yaml").
inline std::string ExampleTestName(std::string n) {
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

}  // namespace gig::testing
