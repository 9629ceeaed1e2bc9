// Nodes made by the framework that keep the line of the config text they
// stand for, so that errors about them still name that line.
#pragma once

#include <yaml-cpp/yaml.h>

namespace gig::internal {

// A deep copy that keeps tags, styles and marks (YAML::Clone resets marks).
YAML::Node CopyKeepingMarks(const YAML::Node& src);

// Gives `node` the mark (line and column) of `like`.
void SetMarkLike(const YAML::Node& node, const YAML::Node& like);

}  // namespace gig::internal
