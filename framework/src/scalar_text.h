// Reading YAML plain scalars as numbers and booleans (YAML 1.2 core
// schema, decimal), shared by validation (params.cpp) and JSON conversion
// (config.cpp) so that both read a value the same way.
#pragma once

#include <optional>
#include <string>

namespace gig::internal {

bool LooksLikeInteger(const std::string& s);
std::optional<long long> ParseInteger(const std::string& s);
// Also .inf/-.inf; overflow gives ±inf and underflow 0, as YAML readers do.
std::optional<double> ParseNumber(const std::string& s);
std::optional<bool> ParseBool(const std::string& s);

}  // namespace gig::internal
