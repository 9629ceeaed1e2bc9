#include "mas_generator.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "expected_degree.h"
#include "generation_warnings.h"
#include "gig/config.h"
#include "gig/mas/model.h"
#include "gig/seeded_random.h"

namespace gig::mas::gen {

namespace {

constexpr double kLayerSpacing = 1.2;  // default altitudes 0, 1.2, 2.4, …

std::string Number(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

Location Where(const Params& p, const std::string& key) {
  const ConfigError e = p.Error(key, "");
  return Location{e.path(), e.line(), e.file()};
}

// A list given once for every layer or once per layer.
std::vector<double> PerLayer(const Params& p, const std::string& key, int layers) {
  const YAML::Node list = p.Raw(key);
  std::vector<double> v;
  for (const auto& item : list) v.push_back(item.as<double>());
  if (v.size() == 1) v.assign(layers, v[0]);
  if (static_cast<int>(v.size()) != layers)
    throw p.Error(key, "expected one value for every layer or one per layer (" +
                           std::to_string(layers) + "), got " + std::to_string(list.size()));
  return v;
}

MasPlan ReadPlan(const Params& p) {
  MasPlan plan;
  const int layers = p.GetInt("layers");
  const std::vector<double> robots = PerLayer(p, "robots", layers);
  const std::vector<double> rho = PerLayer(p, "min_distance", layers);
  std::vector<double> altitudes = p.GetNumberList("altitudes");
  if (altitudes.empty())
    for (int l = 0; l < layers; ++l) altitudes.push_back(kLayerSpacing * l);
  if (static_cast<int>(altitudes.size()) != layers)
    throw p.Error("altitudes", "expected one altitude per layer (" + std::to_string(layers) +
                                   "), or [] for 0, 1.2, 2.4, …; got " + std::to_string(altitudes.size()));
  for (double a : altitudes)
    if (std::abs(a) > kMaxCoordinate)
      throw p.Error("altitudes", "expected altitudes in [-1e6, 1e6], got " + Number(a));
  long long total = 0;
  for (int l = 0; l < layers; ++l) {
    plan.layers.push_back(LayerPlan{static_cast<int>(robots[l]), altitudes[l], rho[l]});
    total += static_cast<long long>(robots[l]);
  }
  if (total > kMaxRobots)
    throw p.Error("robots", "at most " + std::to_string(kMaxRobots) + " robots in all, got " +
                                std::to_string(total));
  if (total < 2) throw p.Error("robots", "expected at least 2 robots in all (a network needs a link)");

  const std::vector<double> box = p.GetNumberList("box");
  if (box.size() != 4 || !(box[0] < box[2]) || !(box[1] < box[3]))
    throw p.Error("box", "expected [x_min, y_min, x_max, y_max] with x_min < x_max and y_min < y_max");
  plan.box = Box{box[0], box[1], box[2], box[3]};
  plan.cross_min_distance = p.GetDouble("cross_min_distance");
  if (const std::string why = CannotFit(plan.layers, plan.box); !why.empty())
    throw p.Error("box", "the robots cannot fit: " + why + "; enlarge the box or lower robots or min_distance");

  plan.rule_text = p.GetString("links");
  std::string why;
  const auto rule = ParseLinkRule(plan.rule_text, why);
  if (!rule) throw p.Error("links", why);
  plan.rule = *rule;
  if (plan.rule.kind == LinkRule::Kind::kKnn && plan.rule.k >= total)
    throw p.Error("links", "knn:" + std::to_string(plan.rule.k) + " needs more than " +
                               std::to_string(plan.rule.k) + " robots, there are " + std::to_string(total));
  if (plan.rule.kind == LinkRule::Kind::kDegree) {
    if (plan.rule.degree >= static_cast<double>(total - 1))
      throw p.Error("links", plan.rule_text + ": a robot has at most " + std::to_string(total - 1) +
                                 " neighbours (" + std::to_string(total) +
                                 " robots); expected a degree below that, or links: complete");
    plan.rule.radius = RadiusForDegree(plan.rule.degree, plan.layers, plan.box);
  }
  plan.kconn = p.GetInt("kconn");
  if (plan.kconn == 2 && total < 3)
    throw p.Error("kconn", "a network of 2 robots has one link, always a bridge; kconn: 2 needs 3 robots at least");
  if (plan.kconn == 2 && total > kMaxTwoEdgeRobots)
    throw p.Error("kconn", "kconn: 2 sorts every pair of robots: at most " + std::to_string(kMaxTwoEdgeRobots) +
                               " robots, got " + std::to_string(total));

  plan.protected_links = p.GetInt("protected_links");
  plan.team = p.GetString("players") == "team";
  plan.period = p.GetInt("period");
  plan.max_move = p.GetDouble("max_move");
  plan.formulation = p.GetString("formulation");
  plan.budget = p.GetInt("budget");
  plan.attacker = p.GetString("attacker");
  plan.targets = p.GetString("targets");
  plan.anticipation = p.GetString("anticipation");
  plan.delta = p.GetDouble("delta");
  plan.c1 = p.GetDouble("c1");
  plan.c2 = p.GetDouble("c2");
  if (!(plan.c2 > plan.c1)) throw p.Error("c2", "expected c2 > c1 (" + Number(plan.c1) + ")");
  plan.max_steps = p.GetInt("max_steps");
  plan.order = p.GetString("order");
  plan.safeguard = p.GetBool("safeguard");
  plan.solver = p.GetString("solver");
  plan.at_box = Where(p, "box");
  plan.at_links = Where(p, "links");
  plan.at_budget = Where(p, "budget");
  plan.at_protected = Where(p, "protected_links");
  plan.at_kconn = Where(p, "kconn");
  return plan;
}

std::string LayerName(int l) { return "L" + std::to_string(l + 1); }

// The weight exponential-decay gives a link of squared length d.
double Weight(const MasPlan& plan, double d) {
  return std::pow(plan.delta, (plan.c1 - d) / (plan.c1 - plan.c2));
}

// k distinct indices of [0, n), drawn by a partial Fisher–Yates shuffle.
std::vector<int> Choose(int k, int n, SeededEngine& engine) {
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  for (int i = 0; i < k; ++i) std::swap(all[i], all[UniformInt(engine, i, n - 1)]);
  all.resize(k);
  std::sort(all.begin(), all.end());
  return all;
}

// One layer's or the cross-layer links as written: complete, none or pairs.
Json LinksText(const std::vector<Json>& pairs, std::size_t all_pairs) {
  if (pairs.empty()) return "none";
  if (pairs.size() == all_pairs) return "complete";
  Json list = Json::array();
  for (const Json& pair : pairs) list.push_back(pair);
  return list;
}

}  // namespace

Schema MasGenerator::ParamSchema() {
  Schema s;
  s.Int("layers", "how many layers of robots").Default(2).Min(1).Max(kMaxLayers);
  s.ListOfScalars("robots", ParamType::kInt,
                  "robots per layer: one count for every layer, or one per layer (at most 100000 in all)")
      .DefaultNode(YAML::Load("[5]"))
      .Min(1)
      .Max(kMaxRobots);
  s.NumberList("altitudes", "each layer's altitude; [] gives 0, 1.2, 2.4, … from the first layer")
      .DefaultNode(YAML::Load("[]"))
      .Min(-kMaxCoordinate)
      .Max(kMaxCoordinate);
  s.NumberList("box", "the area robots are placed in: [x_min, y_min, x_max, y_max]")
      .DefaultNode(YAML::Load("[0, 0, 10, 10]"))
      .Min(-kMaxCoordinate)
      .Max(kMaxCoordinate);
  s.NumberList("min_distance", "ρ_γ: least distance between robots of a layer, for every layer or per layer")
      .DefaultNode(YAML::Load("[1]"))
      .Min(0.0)
      .Max(kMaxCoordinate);
  s.Double("cross_min_distance", "ρ₁₂: least distance (3-D) between robots of different layers")
      .Default(0.0)
      .Min(0.0)
      .Max(kMaxCoordinate);
  s.String("links", "which pairs are linked, by 3-D distance: complete, disk:R, knn:K or degree:K "
                    "(disk:R with R giving K neighbours on average); then the shortest extra links "
                    "that connect the network")
      .Default("disk:2.5");
  s.Int("kconn", "1: connected; 2: then links added, shortest first, until no link is a bridge "
                 "(2-edge-connected, so no single cut disconnects)")
      .Default(1)
      .Min(1)
      .Max(2);
  s.Int("protected_links", "how many links, drawn at random, no attacker may cut").Default(0).Min(0);
  s.Enum("players", {"per-layer", "team"},
         "per-layer: one player P<l> per layer; team: one player, team, moving every robot")
      .Default("per-layer");
  s.Int("period", "c_γ: every player updates at steps that are multiples of this").Default(1).Min(1).Max(1e6);
  s.Double("max_move", "d_γ: the farthest a robot moves in one update").Default(0.2).Min(0.0, true).Max(kMaxCoordinate);
  s.Enum("formulation", {"paper", "linearized"},
         "the players' SDP formulation (mas-operator's default; paper can freeze players, docs/model.md §3)")
      .Default("linearized");
  s.Int("budget", "ψ: links the anticipated attacker cuts; 0: the players anticipate no attacker")
      .Default(1)
      .Min(0);
  s.Enum("attacker", {"jamming-exact", "jamming-greedy", "jamming-greedy-iterative"},
         "the attacker the players anticipate")
      .Default("jamming-exact");
  s.Enum("targets", {"all", "cross-layer", "in-layer"}, "the links the attacker may cut").Default("all");
  s.Enum("anticipation", {"scenarios", "enumerate"}, "how the players anticipate the attacker")
      .Default("scenarios");
  s.Double("delta", "δ of the exponential-decay weight").Default(0.1).Min(0.0, true).Max(1.0);
  s.Double("c1", "c₁ of the weight: squared distance of weight 1").Default(2.0).Min(-1e12).Max(1e12);
  s.Double("c2", "c₂ of the weight: squared distance of weight δ (> c1)").Default(6.0).Min(-1e12).Max(1e12);
  s.Int("max_steps", "the most steps of the run").Default(70).Min(1).Max(1e6);
  s.Enum("order", {"sequential", "simultaneous"}, "the players' update order").Default("sequential");
  s.Bool("safeguard", "the monotone step safeguard").Default(false);
  s.String("solver", "the conic solver plugin of the players' SDPs").Default("csdp").AsName();
  return s;
}

std::unique_ptr<PluginObject> MasGenerator::Create(const CreateContext& ctx) {
  return std::make_unique<MasGenerator>(ReadPlan(ctx.params));
}

Json MasGenerator::Generate(std::uint64_t seed) const {
  std::vector<std::string> notes;
  return GenerateWithNotes(seed, notes);
}

Json MasGenerator::GenerateWithNotes(std::uint64_t seed, std::vector<std::string>& notes) const {
  const MasPlan& plan = plan_;
  SeededEngine engine(seed);
  const Placement placed = PlaceRobots(plan.layers, plan.cross_min_distance, plan.box, engine);
  if (placed.failed_layer >= 0) {
    const LayerPlan& l = plan.layers[placed.failed_layer];
    throw plan.at_box.Error(
        "could not place robot " + std::to_string(placed.failed_robot + 1) + " of layer " +
        LayerName(placed.failed_layer) + " (of " + std::to_string(l.robots) + ") in " +
        std::to_string(kDrawsPerRobot) + " draws: the box is " + Number(plan.box.Width()) + " × " +
        Number(plan.box.Height()) + " = " + Number(plan.box.Width() * plan.box.Height()) +
        ", and its robots at least " + Number(l.min_distance) + " apart (cross-layer " +
        Number(plan.cross_min_distance) + ") cover " + std::to_string(l.robots) + " × π·(" +
        Number(l.min_distance) + "/2)² = " + Number(l.robots * 3.141592653589793 * l.min_distance * l.min_distance / 4) +
        " (random placement fills about half of the area at best); enlarge the box or lower "
        "robots or min_distance");
  }
  const std::vector<Point>& x = placed.points;
  const int n = static_cast<int>(x.size());

  // Links: the rule, then what connects the network. Every link is written
  // as three YAML nodes; the document must stay within what gig run reads.
  const std::size_t max_links = (kMaxConfigNodes - 3 * static_cast<std::size_t>(n)) / 3;
  auto ruled = RuleLinks(plan.rule, x, max_links);
  if (!ruled)
    throw plan.at_links.Error("'" + plan.rule_text + "' links more than " + std::to_string(max_links) +
                              " pairs of the " + std::to_string(n) +
                              " robots: the config would be larger than gig run reads (" +
                              std::to_string(kMaxConfigNodes) + " YAML nodes); choose a sparser rule");
  std::vector<Pair> links = std::move(*ruled);
  if (plan.rule.kind == LinkRule::Kind::kDegree)
    notes.push_back("links " + plan.rule_text + ": disk radius " + Number(plan.rule.radius) +
                    " (expected degree " + Number(plan.rule.degree) + " for robots placed uniformly in the box); " +
                    std::to_string(links.size()) + " pairs within it, a mean degree of " +
                    Number(2.0 * static_cast<double>(links.size()) / n));
  const int components = Components(n, links);
  const std::vector<Pair> added = Connect(x, links);

  std::vector<int> layer_of, number_in_layer;
  for (std::size_t l = 0; l < plan.layers.size(); ++l)
    for (int k = 0; k < plan.layers[l].robots; ++k) {
      layer_of.push_back(static_cast<int>(l));
      number_in_layer.push_back(k + 1);
    }
  auto id = [&](int r) { return LayerName(layer_of[r]) + "." + std::to_string(number_in_layer[r]); };
  if (!added.empty()) {
    std::vector<Pair> listed = added;
    std::sort(listed.begin(), listed.end());
    double longest = 0;
    for (const Pair& a : added) longest = std::max(longest, Distance(x[a.first], x[a.second]));
    std::string list;
    for (std::size_t a = 0; a < listed.size() && a < 10; ++a)
      list += (a ? ", " : "") + id(listed[a].first) + "–" + id(listed[a].second) + " (" +
              Number(Distance(x[listed[a].first], x[listed[a].second])) + ")";
    if (listed.size() > 10) list += ", …";
    notes.push_back("links " + plan.rule_text + " left " + std::to_string(components) +
                    " components; " + std::to_string(added.size()) +
                    " shortest links between them were added to connect the network (the longest " +
                    Number(longest) + "): " + list);
  }

  if (plan.kconn == 2) {
    const std::size_t bridges = Bridges(n, links).size();
    const std::vector<Pair> closing = TwoEdgeConnect(x, links);
    if (links.size() > max_links)
      throw plan.at_kconn.Error("kconn: 2 made " + std::to_string(links.size()) + " links, more than gig run reads");
    if (!closing.empty()) {
      double longest = 0;
      for (const Pair& a : closing) longest = std::max(longest, Distance(x[a.first], x[a.second]));
      notes.push_back("kconn: 2: the network had " + std::to_string(bridges) + " bridges; " +
                      std::to_string(closing.size()) +
                      " shortest links across them were added, so that no link is a bridge (the longest " +
                      Number(longest) + ")");
    }
  }

  // Protected links, drawn among all links.
  if (plan.protected_links > static_cast<int>(links.size()))
    throw plan.at_protected.Error("expected at most the " + std::to_string(links.size()) +
                                  " links of the network, got " + std::to_string(plan.protected_links));
  const std::vector<int> protected_index =
      Choose(plan.protected_links, static_cast<int>(links.size()), engine);
  std::vector<bool> is_protected(links.size(), false);
  for (int k : protected_index) is_protected[k] = true;

  // The attacker's candidates must cover its budget (jamming-* check this at the start).
  std::vector<bool> cuttable(links.size(), false);
  if (plan.budget > 0) {
    int candidates = 0;
    for (std::size_t k = 0; k < links.size(); ++k) {
      const bool cross = layer_of[links[k].first] != layer_of[links[k].second];
      if (is_protected[k] || (plan.targets == "cross-layer" && !cross) ||
          (plan.targets == "in-layer" && cross))
        continue;
      const double d = Distance(x[links[k].first], x[links[k].second]);
      if (Weight(plan, d * d) > 0) {
        ++candidates;
        cuttable[k] = true;
      }
    }
    if (plan.budget > candidates)
      throw plan.at_budget.Error("expected at most " + std::to_string(candidates) +
                                 " (the network's links of targets '" + plan.targets +
                                 "' that are not protected and have weight > 0), got " +
                                 std::to_string(plan.budget));
  }

  // What the network does to its players, said before any of it runs.
  if (const auto cut = DisconnectingCut(n, links, cuttable, plan.budget)) {
    std::string list;
    for (std::size_t c = 0; c < cut->size() && c < 5; ++c)
      list += (c ? ", " : "") + id(links[(*cut)[c]].first) + "–" + id(links[(*cut)[c]].second);
    notes.push_back(std::string(kWarningPrefix) + "every solve will be degenerate: the anticipated " + plan.attacker +
                    " (budget " + std::to_string(plan.budget) + ", targets " + plan.targets +
                    ") disconnects the network by cutting " + list +
                    " whatever the robots do, so every robust λ₂ is 0 and each move is the solver's "
                    "arbitrary choice; use kconn: 2, a denser links rule, protected_links or a lower budget");
  }
  if (plan.formulation == "paper") {
    auto robots_of = [&](int first_layer, int last_layer) {
      std::vector<int> out;
      for (int r = 0; r < n; ++r)
        if (layer_of[r] >= first_layer && layer_of[r] <= last_layer) out.push_back(r);
      return out;
    };
    const int layer_count = static_cast<int>(plan.layers.size());
    std::vector<std::string> frozen;
    if (!plan.team)
      for (int l = 0; l < layer_count; ++l)
        if (FrozenUnderPaper(x, robots_of(l, l))) frozen.push_back("P" + std::to_string(l + 1));
    if (!frozen.empty()) {
      std::string names;
      for (std::size_t f = 0; f < frozen.size(); ++f) names += (f ? ", " : "") + frozen[f];
      notes.push_back(std::string(kWarningPrefix) + (frozen.size() == 1 ? "player " : "players ") + names +
                      (frozen.size() == 1 ? " is" : " are") +
                      " frozen: under formulation paper the robots a player does not move span 3-D, so the "
                      "EDM constraint leaves it no move (docs/model.md §3) and it never moves; use "
                      "formulation: linearized");
    }
  }

  // The model.
  const int num_layers = static_cast<int>(plan.layers.size());
  std::vector<std::vector<Json>> in_layer(num_layers);
  std::vector<Json> cross;
  Json protected_json = Json::array();
  for (std::size_t k = 0; k < links.size(); ++k) {
    const auto [a, b] = links[k];
    if (layer_of[a] == layer_of[b])
      in_layer[layer_of[a]].push_back(Json::array({number_in_layer[a], number_in_layer[b]}));
    else
      cross.push_back(Json::array({id(a), id(b)}));
    if (is_protected[k]) protected_json.push_back(Json::array({id(a), id(b)}));
  }
  Json layers = Json::array();
  std::size_t cross_pairs = static_cast<std::size_t>(n) * (n - 1) / 2;
  for (int l = 0, first = 0; l < num_layers; ++l) {
    const LayerPlan& lp = plan.layers[l];
    const std::size_t m = static_cast<std::size_t>(lp.robots);
    cross_pairs -= m * (m - 1) / 2;
    Json robots = Json::array();
    for (int k = 0; k < lp.robots; ++k) robots.push_back(Json::array({x[first + k].x, x[first + k].y}));
    first += lp.robots;
    layers.push_back(Json{{"name", LayerName(l)},
                          {"altitude", lp.altitude},
                          {"min_distance", lp.min_distance},
                          {"links", LinksText(in_layer[l], m * (m - 1) / 2)},
                          {"robots", robots}});
  }
  Json model{{"game", "mas-connectivity"},
             {"weight", Json{{"plugin", "exponential-decay"}, {"delta", plan.delta}, {"c1", plan.c1},
                             {"c2", plan.c2}}},
             {"layers", layers},
             {"cross_layer", Json{{"links", num_layers > 1 ? LinksText(cross, cross_pairs) : Json("none")},
                                  {"min_distance", plan.cross_min_distance}}},
             {"protected_links", protected_json}};

  // The game: one player per layer (or one team), each anticipating the attacker.
  Json anticipates = "none";
  if (plan.budget > 0)
    anticipates = Json{{"concept", "stackelberg"},
                       {"anticipation", plan.anticipation},
                       {"follower", Json{{"plugin", plan.attacker},
                                         {"budget", plan.budget},
                                         {"targets", plan.targets}}}};
  auto player = [&](const std::string& name, Json controls) {
    return Json{{"name", name},           {"plugin", "mas-operator"},
                {"controls", controls},   {"period", plan.period},
                {"max_move", plan.max_move}, {"formulation", plan.formulation},
                {"anticipates", anticipates}};
  };
  Json players = Json::array();
  if (plan.team) {
    Json all = Json::array();
    for (int l = 0; l < num_layers; ++l) all.push_back(LayerName(l));
    players.push_back(player("team", all));
  } else {
    for (int l = 0; l < num_layers; ++l)
      players.push_back(player("P" + std::to_string(l + 1), Json::array({LayerName(l)})));
  }
  Json game{{"concept", "nash"},
            {"schedule", Json{{"order", plan.order}, {"max_steps", plan.max_steps},
                              {"safeguard", plan.safeguard}}},
            {"players", players}};
  return Json{{"model", model}, {"game", game}, {"solver", Json{{"plugin", plan.solver}}}};
}

}  // namespace gig::mas::gen
