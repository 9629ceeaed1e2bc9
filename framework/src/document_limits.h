// Limits every configuration document is held to at load time, before any
// section is validated: the text is UTF-8, and the tree its aliases expand to
// is small, shallow and free of cycles (YAML aliases share nodes, so a short
// file can expand to an exponential tree or refer to itself). Escapes cannot
// make a scalar that is not UTF-8: yaml-cpp refuses surrogates and code
// points above U+10FFFF. The limits
// themselves are in gig/config.h.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <string_view>

namespace gig::internal {

// Throws ConfigError "<file>:<line>: the file is not valid UTF-8 ..." at the
// line of the first bad byte.
void CheckUtf8Text(std::string_view text, const std::string& file);

// Walks `node` (found at `path`, "" for the document) as its aliases expand
// it. Throws ConfigError naming the key path at which the tree first exceeds
// kMaxConfigNodes nodes, kMaxConfigExpandedBytes of scalar text or
// kMaxConfigDepth levels, or has a cycle ("an alias refers to a node that
// contains it").
void CheckDocumentTree(const YAML::Node& node, const std::string& path, const std::string& file);

}  // namespace gig::internal
