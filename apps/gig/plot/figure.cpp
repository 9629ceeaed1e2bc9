#include "figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace gig::plot {

std::string ScriptBuilder::Block(const std::string& name, const std::vector<std::string>& rows) const {
  std::string out = "$" + name + " << EOD\n";
  for (const auto& r : rows) {
    // Rows are numbers and DataText fields: none can end the block early.
    if (r.find_first_of("\n\r") != std::string::npos || r.rfind("EOD", 0) == 0)
      throw std::logic_error("data block $" + name + ": a row that would end the block");
    out += r + "\n";
  }
  return out + "EOD\n";
}

void ScriptBuilder::Element(const std::string& spec, const std::string& label) {
  specs_.push_back(spec);
  labels_.push_back(label);
}

std::string ScriptBuilder::Command(const std::string& verb) const {
  std::string out = verb + " ";
  for (std::size_t i = 0; i < specs_.size(); ++i) out += (i ? ", \\\n  " : "") + specs_[i];
  return out + "\n";
}

double NiceStep(double range, int max_ticks) {
  if (!(range > 0)) return 1.0;
  const double raw = range / max_ticks;
  const double base = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * base >= raw) return m * base;
  return 10.0 * base;
}

std::string Num(double v) {
  if (!std::isfinite(v)) return "NaN";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::vector<std::vector<std::string>> SeriesRows(const RunData& run, std::vector<SeriesValue> StepData::*member,
                                                 std::size_t count, double& ymin, double& ymax) {
  std::vector<std::vector<std::string>> rows(count);
  std::vector<std::size_t> last(count, run.steps.size());  // step index of the series' last row
  for (std::size_t i = 0; i < run.steps.size(); ++i)
    for (const SeriesValue& v : run.steps[i].*member) {
      if (v.series >= count) continue;
      if (last[v.series] != run.steps.size() && last[v.series] + 1 != i) rows[v.series].emplace_back();
      rows[v.series].push_back(std::to_string(run.steps[i].step) + " " + Num(v.value));
      last[v.series] = i;
      ymin = std::min(ymin, v.value), ymax = std::max(ymax, v.value);
    }
  return rows;
}

std::string StepRange(int first, int last) {
  return "set xrange [" + std::to_string(first) + ":" + std::to_string(std::max(last, first + 1)) + "]\n";
}

std::string UpperFirst(std::string text) {
  if (!text.empty() && text[0] >= 'a' && text[0] <= 'z') text[0] = static_cast<char>(text[0] - 'a' + 'A');
  return text;
}

}  // namespace gig::plot
