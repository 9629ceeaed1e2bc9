// Helpers of the sweep tests: sweep files in a fresh folder, reading the
// tables back, and the test plugins (a generator) on the search path.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../integration/run_helpers.h"

namespace gig::testing {

inline const std::string kTestPlugins = "GIG_PLUGIN_PATH=" + std::string(GIG_TEST_PLUGIN_DIR);

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

// The lines of a CSV file (no quoted line breaks in the tests' files).
inline std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

inline std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) {
      out.push_back(cell);
      cell.clear();
    } else cell += c;
  }
  out.push_back(cell);
  return out;
}

// sweep.csv without the columns named in `drop` (timings).
inline std::string WithoutColumns(const std::string& csv, const std::vector<std::string>& drop) {
  const auto lines = Lines(csv);
  if (lines.empty()) return "";
  const auto header = Cells(lines[0]);
  std::string out;
  for (const auto& line : lines) {
    const auto cells = Cells(line);
    for (std::size_t c = 0; c < cells.size(); ++c)
      if (c >= header.size() || std::find(drop.begin(), drop.end(), header[c]) == drop.end()) out += cells[c] + "|";
    out += "\n";
  }
  return out;
}

// The column `name` of every data row.
inline std::vector<std::string> Column(const std::string& csv, const std::string& name) {
  const auto lines = Lines(csv);
  std::vector<std::string> out;
  if (lines.empty()) return out;
  const auto header = Cells(lines[0]);
  const auto at = std::find(header.begin(), header.end(), name) - header.begin();
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto cells = Cells(lines[i]);
    out.push_back(static_cast<std::size_t>(at) < cells.size() ? cells[at] : "<missing>");
  }
  return out;
}

// A sweep of 8 random 3×3 games under fictitious play (test-finite-generator).
inline std::string GeneratorSweep(const std::string& dir, int seeds = 8) {
  const std::string path = dir + "/seeds.yaml";
  WriteText(path, "generator: {plugin: test-finite-generator, actions: 3, max_steps: 60}\n"
                  "seeds: {from: 1, to: " + std::to_string(seeds) + "}\n"
                  "set:\n  game.schedule.tolerance: [0.001, 0.1]\n"
                  "metrics: [value, steps]\n");
  return path;
}

}  // namespace gig::testing
