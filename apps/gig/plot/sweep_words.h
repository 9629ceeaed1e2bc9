// The words of a sweep's figures and page: an axis value as a short text
// (its label when the sweep gives one, its compare name, else a readable
// rendering that never shows JSON's braces and quotes, cut when long), and
// each metric in the game's language (run.json's `language` of a finished
// point: "λ₂ (algebraic connectivity)", "λ₂ under the worst anticipated
// attack"), never the raw key.
#pragma once

#include <string>
#include <vector>

#include "gig/game.h"

namespace gig::plot {

struct SweepData;

// A value as short readable text: a string as it is, a number as %g, an
// object's scalars in key order ("stackelberg jamming-exact budget 1": the
// values of plugin, concept and name alone, others after their key), a
// list's items comma-separated; at most `max_chars` characters (then "…").
std::string ShortValueText(const Json& value, std::size_t max_chars = 48);

// The text of value `value` of axis `axis` in the figures and tables: the
// axis's `labels` in sweep.json when it has them, the compare names of the
// compare axis, else ShortValueText.
std::string AxisValueText(const SweepData& sweep, const std::string& axis, const Json& value);

// "axis=value, ..." of a group, with AxisValueText; "all points" when empty.
std::string GroupText(const SweepData& sweep, const Json& group);
// The group's values alone (for a tick label; the axes are the x label).
std::string GroupValuesText(const SweepData& sweep, const Json& group);

// Drops the leading words that all of two or more `texts` share (each keeps
// one word at least), so that tick labels show what tells them apart;
// returns the words dropped ("" when none).
std::string DropCommonLead(std::vector<std::string>& texts);

// How the game speaks (run.json's `language`), as read from the sweep's
// first finished point with one; empty words when none could be read.
struct SweepLanguage {
  std::string value_key;  // run.json's value_name: "lambda2"
  std::string value_symbol, value_name, follower_action, follower_outcome;
  // sweep.json's follower_words, the assessed follower's own: "under the worst 1-link attack".
  std::string follower_words;
};
SweepLanguage ReadSweepLanguage(const SweepData& sweep);

// A metric in words, for an axis label: "λ₂ (algebraic connectivity)",
// "steps run", "wall time (s)". `short_form`: the symbol alone for value.
std::string MetricWords(const std::string& metric, const SweepLanguage& language, bool short_form = false);

}  // namespace gig::plot
