// Names as one fragment of a message: "a, b, c".
#pragma once

#include <string>
#include <vector>

namespace gig::sweep {

inline std::string CommaList(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace gig::sweep
