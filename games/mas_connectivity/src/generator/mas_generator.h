// The `mas` generator: a random multi-layer robot network and the game on
// it, as a complete config of the mas-connectivity game (docs/config.md,
// "gig generate"):
//   gig generate mas --layers 3 --robots 20,20,20 --links disk:2.5 --seed 7
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gig/generator.h"
#include "gig/plugin.h"
#include "link_rule.h"
#include "placement.h"

namespace gig::mas::gen {

// At most this many robots in all (a generated file must also stay within
// what `gig run` reads: docs/config.md, Limits).
inline constexpr int kMaxRobots = 100000;
inline constexpr int kMaxLayers = 100;
// kconn: 2 sorts every pair of robots: at most this many robots.
inline constexpr int kMaxTwoEdgeRobots = 2000;

// Where a parameter was given, for errors raised while generating.
struct Location {
  std::string path;
  int line = -1;
  std::string file;
  ConfigError Error(const std::string& message) const { return ConfigError(path, message, line, file); }
};

// Everything a document is made from, read and checked once from the params.
struct MasPlan {
  std::vector<LayerPlan> layers;
  double cross_min_distance = 0;
  Box box;
  std::string rule_text;
  LinkRule rule;
  int kconn = 1;  // 2: links added until no link is a bridge
  int protected_links = 0;
  bool team = false;
  int period = 1;
  double max_move = 0.2;
  std::string formulation;
  int budget = 1;
  std::string attacker, targets, anticipation;
  double delta = 0.1, c1 = 2, c2 = 6;
  int max_steps = 70;
  std::string order;
  bool safeguard = false;
  std::string solver;
  Location at_box, at_links, at_budget, at_protected, at_kconn;
};

class MasGenerator : public Generator, public GenerationNotes {
 public:
  static Schema ParamSchema();
  static std::unique_ptr<PluginObject> Create(const CreateContext& ctx);
  explicit MasGenerator(MasPlan plan) : plan_(std::move(plan)) {}

  Json Generate(std::uint64_t seed) const override;
  Json GenerateWithNotes(std::uint64_t seed, std::vector<std::string>& notes) const override;

 private:
  MasPlan plan_;
};

}  // namespace gig::mas::gen
