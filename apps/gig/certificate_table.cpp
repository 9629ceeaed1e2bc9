#include "certificate_table.h"

#include <cstdio>
#include <string>

namespace gig::app {

namespace {

std::string Cell(const Json& obj, const char* key) {
  if (!obj.is_object() || !obj.contains(key) || !obj[key].is_number()) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", obj[key].get<double>());
  return text;
}

// What the follower's reply at the deviation rests on: enumeration (with
// the gap to it) or the follower's declaration.
std::string FollowerCell(const Json& p) {
  if (!p.contains("follower") || !p["follower"].is_object()) return "none";
  const Json& f = p["follower"];
  std::string s = f.value("exact", false) ? "exact" : "heuristic";
  if (f.value("enumerated", false))
    s += ", enumerated " + std::to_string(f.value("actions", 0L)) + ", gap " + Cell(f, "gap");
  return s;
}

}  // namespace

void PrintCertificate(const Json& c, std::ostream& out) {
  char line[512];
  std::snprintf(line, sizeof line, "%-12s %12s %12s %12s %12s %12s %12s %9s  %s\n", "player", "epsilon",
                "gain/value", "value_now", "value_best", "true_now", "true_best", "work_set", "follower");
  out << line;
  for (const auto& p : c.value("players", Json::array())) {
    const Json response = p.value("response", Json::object());
    const std::string work =
        response.contains("working_set") ? response["working_set"].dump() : std::string("-");
    std::snprintf(line, sizeof line, "%-12s %12s %12s %12s %12s %12s %12s %9s  %s\n",
                  p.value("name", std::string("?")).c_str(), Cell(p, "epsilon").c_str(),
                  Cell(p, "relative_gain").c_str(), Cell(p, "value_now").c_str(), Cell(p, "value_best").c_str(),
                  Cell(p, "true_value_now").c_str(), Cell(p, "true_value_best").c_str(), work.c_str(),
                  FollowerCell(p).c_str());
    out << line;
    if (response.contains("status") && response["status"] != "optimal")
      out << "  " << p.value("name", std::string("?")) << ": solver status "
          << response["status"].get<std::string>() << "\n";
  }
  out << "NashConv: " << Cell(c, "nash_conv") << "   epsilon: " << Cell(c, "epsilon")
      << "   largest gain/value: " << Cell(c, "relative_epsilon") << " (threshold "
      << Cell(c, "epsilon_threshold") << ")   (" << Cell(c, "seconds") << " s)\n"
      << "verdict: " << c.value("verdict", std::string("-")) << "\n";
}

}  // namespace gig::app
