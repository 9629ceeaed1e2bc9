// What the conformance kits share: a plugin made by name from a YAML
// parameter section (validated against its schema, as a config would be),
// the fixture through which a kit gets instances of a game family, and the
// list of failures a check returns. Nothing here knows a game family: the
// MAS fixture is mas_fixture.h, the markets fixture markets_fixture.h.
//
// The kits are header-only and test-framework neutral: each Check* function
// returns the failures it found (empty: the plugin conforms); gtest.h turns
// them into one-line GoogleTest suites.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "gig/game.h"
#include "gig/registry.h"
#include "gig/slot.h"

namespace gig::testing {

// One line per violated rule, each naming the plugin and the instance.
using Failures = std::vector<std::string>;

// The registry every kit uses by default: the default search path (the
// built-in plugins beside libgig.so, then GIG_PLUGIN_PATH).
inline const Registry& DefaultRegistry() {
  static Registry* registry = [] {
    auto* r = new Registry();
    r->Discover();
    return r;
  }();
  return *registry;
}

// Plugin `name` of `kind` made from `params_yaml` (a map, without the
// `plugin` key, e.g. "{budget: 2}"), validated like a config section.
// Throws ConfigError / PluginError as a run would.
template <typename T>
std::shared_ptr<T> MakePlugin(const Registry& registry, const std::string& kind,
                              const std::string& name, const std::string& params_yaml,
                              std::shared_ptr<const Game> game, SlotSection* slot_out = nullptr) {
  YAML::Node node = YAML::Load(params_yaml.empty() ? "{}" : params_yaml);
  if (node.IsNull()) node = YAML::Node(YAML::NodeType::Map);
  node["plugin"] = name;
  SlotSection slot = ValidateSlot(registry, kind, node, kind, SourceInfo{"<conformance kit>"});
  auto made = CreateFromSlot<T>(registry, kind, slot, std::move(game));
  if (slot_out) *slot_out = slot;
  return made;
}

inline bool Near(double a, double b, double rel = 1e-8) {
  return std::abs(a - b) <= rel * std::max({1.0, std::abs(a), std::abs(b)});
}

// A game family's instances for the family-neutral kits (follower_kit.h):
// the game of instance `seed` and the state to check plugins at. A family
// ships one (MasFixture, MarketsFixture); an out-of-tree family writes its own.
class GameFixture {
 public:
  virtual ~GameFixture() = default;
  virtual std::string name() const = 0;  // for messages, e.g. "mas random 2+3"
  virtual std::shared_ptr<const Game> MakeGame(const Registry& registry, unsigned seed) const = 0;
  // The state plugins are checked at (default: the game's initial state).
  virtual std::unique_ptr<State> MakeState(const Game& game, unsigned seed) const {
    (void)seed;
    return game.InitialState();
  }
};

// The game of a model section (YAML text, with its `game:` key), made through
// the registry as a config's `model` would be.
inline std::shared_ptr<const Game> MakeGameFromModel(const Registry& registry,
                                                    const std::string& model_yaml) {
  SlotSection slot = ValidateSlot(registry, kind::kGame, YAML::Load(model_yaml), "model",
                                  SourceInfo{"<conformance kit>"}, "game");
  return CreateFromSlot<Game>(registry, kind::kGame, slot, nullptr);
}

}  // namespace gig::testing
