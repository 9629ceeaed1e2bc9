// What the conformance kits share: a plugin made by name from a YAML
// parameter section (validated against its schema, as a config would be),
// random MAS instances, and the list of failures a check returns.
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
#include "gig/mas/mas_game.h"
#include "gig/mas/network.h"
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

// A random two-layer MAS model: `uavs` robots at altitude 1.2 and `ugvs` at
// 0 in a 4×4 square, at least 1.05 apart within a layer (ρ = 1), every link
// present (in-layer complete, cross-layer complete, ρ₁₂ = 1.2 = the layers'
// separation), `protect` random links protected; the paper's weights.
inline std::string RandomMasModel(unsigned seed, int uavs = 3, int ugvs = 3, int protect = 2) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(0.0, 4.0);
  std::ostringstream out;
  out << "game: mas-connectivity\n"
      << "weight: {plugin: exponential-decay, delta: 0.1, c1: 2.0, c2: 6.0}\n"
      << "cross_layer: {links: complete, min_distance: 1.2}\n"
      << "layers:\n";
  std::vector<std::string> ids;
  const char* names[2] = {"uav", "ugv"};
  const int counts[2] = {uavs, ugvs};
  for (int l = 0; l < 2; ++l) {
    std::vector<std::pair<double, double>> placed;
    while (static_cast<int>(placed.size()) < counts[l]) {
      const double x = coord(rng), y = coord(rng);
      bool far = true;
      for (auto [px, py] : placed) far = far && std::hypot(x - px, y - py) >= 1.05;
      if (far) placed.emplace_back(x, y);
    }
    out << "  - name: " << names[l] << "\n    altitude: " << (l == 0 ? 1.2 : 0.0)
        << "\n    min_distance: 1.0\n    links: complete\n    robots: [";
    for (std::size_t k = 0; k < placed.size(); ++k) {
      out << (k ? ", " : "") << "[" << placed[k].first << ", " << placed[k].second << "]";
      ids.push_back(std::string(names[l]) + "." + std::to_string(k + 1));
    }
    out << "]\n";
  }
  // Protected links: distinct random pairs of robots.
  out << "protected_links: [";
  std::vector<std::pair<int, int>> chosen;
  std::uniform_int_distribution<int> robot(0, static_cast<int>(ids.size()) - 1);
  while (static_cast<int>(chosen.size()) < protect) {
    int a = robot(rng), b = robot(rng);
    if (a == b) continue;
    if (a > b) std::swap(a, b);
    bool seen = false;
    for (auto pair : chosen) seen = seen || pair == std::make_pair(a, b);
    if (seen) continue;
    out << (chosen.empty() ? "" : ", ") << "[" << ids[a] << ", " << ids[b] << "]";
    chosen.emplace_back(a, b);
  }
  out << "]\n";
  return out.str();
}

// The game of a model section (YAML text), made through the registry.
inline std::shared_ptr<const mas::MasGame> MakeMasGame(const Registry& registry,
                                                       const std::string& model_yaml) {
  SlotSection slot = ValidateSlot(registry, kind::kGame, YAML::Load(model_yaml), "model",
                                  SourceInfo{"<conformance kit>"}, "game");
  auto game = CreateFromSlot<Game>(registry, kind::kGame, slot, nullptr);
  auto mas_game = std::dynamic_pointer_cast<const mas::MasGame>(game);
  if (!mas_game) throw PluginError("the conformance kits need the mas-connectivity game");
  return mas_game;
}

// λ₂ of the network at `positions` without the links in `cut`.
inline double Lambda2Without(const mas::Model& model, const Eigen::MatrixXd& positions,
                             const std::vector<int>& cut) {
  std::vector<bool> removed(model.links().size(), false);
  for (int k : cut) removed[k] = true;
  return mas::AlgebraicConnectivity(mas::Laplacian(
      model.num_robots(), model.links(), mas::LinkWeights(model, positions), removed));
}

inline bool Near(double a, double b, double rel = 1e-8) {
  return std::abs(a - b) <= rel * std::max({1.0, std::abs(a), std::abs(b)});
}

}  // namespace gig::testing
