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

std::string Num(double v) {
  if (!std::isfinite(v)) return "NaN";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace gig::plot
