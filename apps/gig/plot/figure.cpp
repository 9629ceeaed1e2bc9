#include "figure.h"

#include <cmath>
#include <cstdio>

namespace gig::plot {

std::string ScriptBuilder::Block(const std::string& name, const std::vector<std::string>& rows) const {
  std::string out = "$" + name + " << EOD\n";
  for (const auto& r : rows) out += r + "\n";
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

std::string GpString(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string DataText(const std::string& text) {
  std::string out = "\"";
  for (char c : text) out += c == '"' ? '\'' : c;
  return out + "\"";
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

}  // namespace gig::plot
