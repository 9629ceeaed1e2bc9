// JSON that comes from outside (a run.json to plot, report or resume).
// nlohmann's parser, dump and destructor recurse once per level, so a
// document nested a few hundred thousand levels deep exhausts the stack. This
// parses with a cap on the depth instead, before any such value exists.
#pragma once

#include <string>

#include "gig/game.h"

namespace gig {

// Far deeper than anything gig writes (a run.json nests about 8 levels).
inline constexpr int kMaxJsonDepth = 64;

// Thrown by ParseBoundedJson for a document nested deeper than its limit.
struct JsonTooDeep {};

// Json::parse(text), but throws JsonTooDeep beyond `max_depth` levels; its
// other errors (parse_error, out_of_range) are nlohmann's.
GIG_API Json ParseBoundedJson(const std::string& text, int max_depth = kMaxJsonDepth);

// The same, with every failure (too deep included) a discarded value.
GIG_API Json ParseBoundedJsonOrDiscarded(const std::string& text, int max_depth = kMaxJsonDepth);

}  // namespace gig
