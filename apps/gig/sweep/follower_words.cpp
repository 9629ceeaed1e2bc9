#include "follower_words.h"

#include <algorithm>
#include <cmath>

#include "gig/follower.h"
#include "gig/follower_words.h"

namespace gig::sweep {

namespace {

// The assessor's section of the config as run: `assess`, else the first
// follower a player anticipates (as Compose chooses the assessor).
Json AssessorSection(const Json& config) {
  if (config.contains("assess") && config["assess"].is_object()) return config["assess"];
  if (config.contains("game") && config["game"].contains("players") && config["game"]["players"].is_array())
    for (const Json& player : config["game"]["players"]) {
      const Json anticipates = player.value("anticipates", Json());
      if (anticipates.is_object() && anticipates.contains("follower") && anticipates["follower"].is_object())
        return anticipates["follower"];
    }
  return Json();
}

std::string BudgetText(double v) {
  if (v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  std::string s = std::to_string(v);
  s.erase(s.find_last_not_of('0') + 1);
  return s;
}

}  // namespace

std::string FollowerWords(const Composition& composition) {
  if (!composition.assessor) return "";
  if (const auto* own = dynamic_cast<const FollowerOutcomeWords*>(composition.assessor.get())) return own->OutcomeWords();
  const Json section = AssessorSection(composition.config);
  if (!section.is_object() || !section.contains("budget") || !section["budget"].is_number()) return "";
  const FollowerProperties p = composition.assessor->Properties();
  const auto& items = p.action.items;
  const bool links = std::find(items.begin(), items.end(), "links") != items.end();
  const bool robots = std::find(items.begin(), items.end(), "robots") != items.end();
  const double budget = section["budget"].get<double>();
  const std::string plugin = section.value("plugin", "");
  const std::string by = p.exact ? "the worst " : "the ";
  const std::string of = p.exact ? "" : " of " + plugin;
  if (links && robots) return "under " + by + "attack of cost at most " + BudgetText(budget) + of;
  if (links) {
    const std::string targets = section.value("targets", "all");
    const std::string kind = targets == "cross-layer" || targets == "in-layer" ? " " + targets : "";
    return "under " + by + BudgetText(budget) + "-link" + kind + " attack" + of;
  }
  if (robots) return "after " + by + "loss of " + BudgetText(budget) + (budget == 1 ? " robot" : " robots") + of;
  return "";
}

}  // namespace gig::sweep
