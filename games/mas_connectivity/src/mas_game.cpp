#include "gig/mas/mas_game.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "close_pairs.h"
#include "gig/error.h"
#include "gig/mas/attack.h"
#include "gig/memory_estimate.h"
#include "gig/mas/memory_plan.h"
#include "gig/mas/network.h"
#include "gig/mas/topology.h"
#include "gig/registry.h"
#include "gig/slot.h"
#include "gig/text.h"

namespace gig::mas {

std::unique_ptr<State> MasGame::InitialState() const {
  return std::make_unique<MasState>(model_->initial_positions());
}

double MasGame::Value(const State& state) const { return Lambda2(*model_, AsMas(state)); }

std::vector<std::string> MasGame::UncontrolledNotes(
    const std::vector<std::string>& controlled) const {
  const std::set<std::string> owned(controlled.begin(), controlled.end());
  std::vector<std::string> notes;
  for (const Layer& layer : model_->layers()) {
    std::vector<std::string> fixed;
    for (int r : layer.robots)
      if (!owned.count(model_->robot_ids()[r])) fixed.push_back(model_->robot_ids()[r]);
    if (fixed.empty()) continue;
    std::string list;
    for (const auto& id : fixed) list += (list.empty() ? "" : ", ") + id;
    notes.push_back(fixed.size() == layer.robots.size()
                        ? "layer " + layer.name + ": no player controls it; its " +
                              std::to_string(fixed.size()) + " robots (" + list + ") stay fixed"
                        : "layer " + layer.name + ": no player controls " + list +
                              "; they stay fixed");
  }
  return notes;
}

Json MasGame::Describe(const State& state) const {
  const MasState& ms = AsMas(state);
  const auto& x = ms.positions();
  Json positions = Json::array();
  for (int i = 0; i < x.rows(); ++i) positions.push_back({x(i, 0), x(i, 1), x(i, 2)});
  const NetworkOf net = StateNetwork(*model_, ms);
  const Eigen::VectorXd& w = net.weights;
  Json j = Json::object();
  j["lambda2"] = Lambda2(*model_, net);
  // Connectivity from the graph (Boost.Graph), not from a float test on λ₂;
  // a lost robot (isolated, all its links gone) is not a component.
  const Topology topo = AnalyseTopology(model_->num_robots(), model_->links(), w, net.removed);
  j["components"] = topo.num_components - static_cast<int>(ms.failed().size());
  Json bridges = Json::array();
  for (int b : topo.bridges) bridges.push_back(LinkName(b));
  j["bridges"] = bridges;
  j["positions"] = positions;
  // One weight per link, in the order of the model's "links" (for plots).
  j["weights"] = std::vector<double>(w.data(), w.data() + w.size());
  // What realised attacks did (empty lists when nothing happened).
  Json spoofed = Json::array(), jammed = Json::array(), failed = Json::array();
  for (int r : ms.pinned()) spoofed.push_back(model_->robot_ids()[r]);
  for (int k : ms.jammed()) jammed.push_back(LinkName(k));
  for (int r : ms.failed()) failed.push_back(model_->robot_ids()[r]);
  j["spoofed"] = spoofed;
  j["jammed"] = jammed;
  j["failed"] = failed;
  // Links a designer protected beyond the model's: only when there are some,
  // so that the records of runs without a designer are what they were.
  if (!ms.hardened().empty()) {
    Json hardened = Json::array();
    for (int k : ms.hardened()) hardened.push_back(LinkName(k));
    j["hardened"] = hardened;
  }
  return j;
}

std::vector<std::pair<std::string, double>> MasGame::Columns(const State& state) const {
  const auto& x = AsMas(state).positions();
  std::vector<std::pair<std::string, double>> cols;
  for (int i = 0; i < x.rows(); ++i)
    for (int c = 0; c < 3; ++c)
      cols.emplace_back(model_->robot_ids()[i] + "." + "xyz"[c], x(i, c));
  return cols;
}

Json MasGame::LinkName(int link) const {
  const Link& l = model_->links()[link];
  return Json::array({model_->robot_ids()[l.i], model_->robot_ids()[l.j]});
}

Json MasGame::RecordAction(const Action& action) const {
  const auto* attack = dynamic_cast<const NetworkAttack*>(&action);
  // A link cut keeps the record it always had (its own description).
  if (!attack || attack->robots().empty()) return action.ToJson();
  Json links = Json::array(), robots = Json::array();
  for (int k : attack->links()) links.push_back(LinkName(k));
  for (int r : attack->robots()) robots.push_back(model_->robot_ids()[static_cast<std::size_t>(r)]);
  return Json{{"links", links}, {"robots", robots}};
}

std::optional<double> MasGame::ValueUnderRule(const std::string& rule, const State& state,
                                              const Action& action) const {
  const auto* attack = dynamic_cast<const NetworkAttack*>(&action);
  if (rule != kRemainingNetworkRule || !attack) return std::nullopt;
  return Lambda2AfterAttack(*model_, StateNetwork(*model_, AsMas(state)), attack->links(),
                            attack->robots());
}

Json MasGame::DescribeModel() const {
  Json j = Json::object();
  j["robots"] = model_->robot_ids();
  Json layers = Json::array();
  for (const auto& layer : model_->layers()) {
    Json robots = Json::array();
    for (int r : layer.robots) robots.push_back(model_->robot_ids()[r]);
    layers.push_back({{"name", layer.name}, {"altitude", layer.altitude},
                      {"min_distance", layer.min_distance}, {"robots", robots}});
  }
  j["layers"] = layers;
  Json links = Json::array();
  for (int k = 0; k < static_cast<int>(model_->links().size()); ++k) {
    const Link& l = model_->links()[k];
    links.push_back({{"robots", LinkName(k)},
                     {"kind", l.kind == LinkKind::kInLayer ? "in-layer" : "cross-layer"},
                     {"protected", l.is_protected}});
  }
  j["links"] = links;
  return j;
}

std::vector<int> MasGame::ResolveRobots(const Params& params, const std::string& key) const {
  const YAML::Node list = params.Raw(key);
  std::vector<int> robots;
  std::set<int> seen;
  auto add = [&](int r, const YAML::Node& at, const std::string& sub) {
    if (!seen.insert(r).second)
      throw params.ErrorAt(sub, at, "robot " + model_->robot_ids()[r] + " is listed twice");
    robots.push_back(r);
  };
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string name = list[k].Scalar();
    const std::string sub = JoinPath(key, static_cast<int>(k));
    if (int l = model_->FindLayer(name); l >= 0) {
      for (int r : model_->layers()[l].robots) add(r, list[k], sub);
    } else if (int r = model_->FindRobot(name); r >= 0) {
      add(r, list[k], sub);
    } else {
      std::string known;
      for (const auto& layer : model_->layers()) known += (known.empty() ? "" : ", ") + layer.name;
      throw params.ErrorAt(sub, list[k],
                           "no layer or robot named '" + name + "' (layers: " + known +
                               "; robot ids are <layer>.<k>, e.g. " + model_->robot_ids()[0] + ")");
    }
  }
  return robots;
}

const MasGame& AsMasGame(const std::shared_ptr<const Game>& game, const std::string& plugin) {
  auto* g = dynamic_cast<const MasGame*>(game.get());
  if (!g) throw PluginError("plugin '" + plugin + "' works only with the mas-connectivity game");
  return *g;
}

// ---------------------------------------------------------------------------
// Parsing the `model` section.

Schema MasGameSchema() {
  auto layer = std::make_shared<Schema>();
  layer->String("name", "layer name; robot ids are <name>.<k>, k from 1").Required().AsName();
  layer->Double("altitude", "fixed altitude z of every robot of the layer")
      .Default(0.0)
      .Min(-kMaxCoordinate)
      .Max(kMaxCoordinate);
  layer->Double("min_distance", "ρ_γ: least distance between two robots of the layer")
      .Default(0.0)
      .Min(0.0)
      .Max(kMaxCoordinate);
  layer->Any("links", "in-layer links: complete, none, or [[a, b], ...] with a, b the robots' "
                      "numbers k (from 1) or ids")
      .Default("complete");
  layer->ListOfScalars("robots", ParamType::kNumberList,
                       "initial positions [[x, y], ...] (z is the altitude)")
      .Required()
      .Min(-kMaxCoordinate)
      .Max(kMaxCoordinate);
  auto cross = std::make_shared<Schema>();
  cross->Any("links", "cross-layer links: complete, none, or [[id, id], ...]").Default("complete");
  cross->Double("min_distance", "ρ₁₂: least distance between robots of different layers")
      .Default(0.0)
      .Min(0.0)
      .Max(kMaxCoordinate);
  Schema s;
  s.Slot("weight", kWeightKind,
         "link weight function f of squared distance: {plugin: exponential-decay, ...}")
      .Required();
  s.ListOf("layers", layer, "the layers of robots").Required();
  s.Object("cross_layer", cross, "links and minimum distance between layers")
      .DefaultNode(YAML::Load("{}"));
  s.Any("protected_links", "links no attacker may cut: [[id, id], ...]")
      .DefaultNode(YAML::Load("[]"));
  return s;
}

namespace {

std::string FormatPoint(const Eigen::RowVector3d& p) {
  std::ostringstream o;
  o << "(" << p(0) << ", " << p(1) << ", " << p(2) << ")";
  return o.str();
}

// A robot reference inside a layer: its number k (from 1) or its id.
int ResolveInLayer(const Params& lp, const std::string& sub, const YAML::Node& node,
                   const Layer& layer, const std::vector<std::string>& ids) {
  const std::string text = node.IsScalar() ? node.Scalar() : "";
  try {
    std::size_t used = 0;
    int k = std::stoi(text, &used);
    if (used == text.size()) {
      if (k < 1 || k > static_cast<int>(layer.robots.size()))
        throw lp.ErrorAt(sub, node, "no robot " + text + " in layer '" + layer.name + "' (it has " +
                                        std::to_string(layer.robots.size()) + " robots, numbered from 1)");
      return layer.robots[k - 1];
    }
  } catch (const std::invalid_argument&) {
  } catch (const std::out_of_range&) {
  }
  for (int r : layer.robots)
    if (ids[r] == text) return r;
  throw lp.ErrorAt(sub, node, "no robot '" + Printable(text) + "' in layer '" + layer.name + "'");
}

int ResolveId(const Params& p, const std::string& sub, const YAML::Node& node,
              const std::vector<std::string>& ids) {
  const std::string text = node.IsScalar() ? node.Scalar() : "";
  for (int r = 0; r < static_cast<int>(ids.size()); ++r)
    if (ids[r] == text) return r;
  throw p.ErrorAt(sub, node,
                  "no robot '" + Printable(text) + "' (robot ids are <layer>.<k>, e.g. " + ids[0] + ")");
}

// A list of pairs [[a, b], ...]; returns the pairs of robot indices.
template <typename Resolve>
std::vector<std::pair<int, int>> ParsePairs(const Params& p, const std::string& key,
                                            const YAML::Node& list, Resolve resolve) {
  if (!list.IsSequence()) throw p.ErrorAt(key, list, "expected complete, none, or a list of pairs [a, b]");
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string sub = JoinPath(key, static_cast<int>(k));
    if (!list[k].IsSequence() || list[k].size() != 2)
      throw p.ErrorAt(sub, list[k], "expected a pair [a, b]");
    const int a = resolve(JoinPath(sub, 0), list[k][0]);
    const int b = resolve(JoinPath(sub, 1), list[k][1]);
    if (a == b) throw p.ErrorAt(sub, list[k], "a link needs two different robots");
    pairs.emplace_back(a, b);
  }
  return pairs;
}

// The number of links the sections ask for, counted without making them
// (a list counts its pairs; repeats are removed later).
double PlannedLinks(const std::vector<Params>& layer_params, const Params& cross,
                    const std::vector<Layer>& layers) {
  const auto is = [](const YAML::Node& spec, const char* word) {
    return spec.IsScalar() && spec.Scalar() == word;
  };
  double links = 0.0, robots = 0.0, squares = 0.0;
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const double k = static_cast<double>(layers[l].robots.size());
    robots += k;
    squares += k * k;
    const YAML::Node spec = layer_params[l].Raw("links");
    if (is(spec, "complete")) links += k * (k - 1.0) / 2.0;
    else if (spec.IsSequence()) links += static_cast<double>(spec.size());
  }
  const YAML::Node spec = cross.Raw("links");
  if (is(spec, "complete")) links += (robots * robots - squares) / 2.0;
  else if (spec.IsSequence()) links += static_cast<double>(spec.size());
  return links;
}

}  // namespace

MemoryPlan MasGame::PlannedMemory() const { return NetworkMemory(SizeOf(*model_)); }

std::unique_ptr<PluginObject> CreateMasGame(const CreateContext& ctx) {
  const Params& p = ctx.params;
  if (!ctx.registry) throw PluginError("mas-connectivity needs the registry to create its weight");

  // Weight function, a plugin of its own.
  SlotSection weight_slot = ValidateSlot(*ctx.registry, kWeightKind, p.Raw("weight"),
                                         JoinPath(p.path(), "weight"), p.source());
  auto weight = CreateFromSlot<WeightFunction>(*ctx.registry, kWeightKind, weight_slot, nullptr);

  std::vector<Layer> layers;
  std::vector<std::string> ids;
  std::vector<Eigen::RowVector3d> positions;
  std::vector<Params> layer_params = p.Children("layers");
  if (layer_params.empty()) throw p.Error("layers", "expected at least one layer");
  for (const Params& lp : layer_params) {
    Layer layer;
    layer.name = lp.GetString("name");
    if (layer.name.empty() || layer.name.find('.') != std::string::npos)
      throw lp.Error("name", "a layer name must be non-empty and contain no '.'");
    for (const auto& other : layers)
      if (other.name == layer.name) throw lp.Error("name", "two layers are named '" + layer.name + "'");
    layer.altitude = lp.GetDouble("altitude");
    layer.min_distance = lp.GetDouble("min_distance");
    const YAML::Node robots = lp.Raw("robots");
    if (!robots.IsSequence() || robots.size() == 0)
      throw lp.Error("robots", "expected a non-empty list of positions [x, y]");
    for (std::size_t k = 0; k < robots.size(); ++k) {
      const std::string sub = JoinPath("robots", static_cast<int>(k));
      const YAML::Node r = robots[k];
      if (!r.IsSequence() || (r.size() != 2 && r.size() != 3))
        throw lp.ErrorAt(sub, r, "expected a position [x, y] (or [x, y, z] with z the altitude)");
      Eigen::RowVector3d pos;
      for (std::size_t c = 0; c < r.size(); ++c) {
        try {
          pos(c) = r[c].as<double>();
        } catch (const YAML::Exception&) {
          throw lp.ErrorAt(JoinPath(sub, static_cast<int>(c)), r[c],
                           "expected a number, got \"" + r[c].Scalar() + "\"");
        }
      }
      if (r.size() == 2) pos(2) = layer.altitude;
      if (std::abs(pos(2) - layer.altitude) > 1e-12)
        throw lp.ErrorAt(sub, r, "z must equal the layer's altitude " + std::to_string(layer.altitude));
      layer.robots.push_back(static_cast<int>(ids.size()));
      ids.push_back(layer.name + "." + std::to_string(k + 1));
      positions.push_back(pos);
    }
    layers.push_back(layer);
  }
  const int n = static_cast<int>(ids.size());
  Eigen::MatrixXd x(n, 3);
  for (int i = 0; i < n; ++i) x.row(i) = positions[i];

  // A network too large for the memory is refused before its links are made
  // (the players' and attackers' needs are added at composition).
  const NetworkSize size{n, PlannedLinks(layer_params, p.Child("cross_layer"), layers)};
  RequireMemory(NetworkMemory(size), JoinPath(p.path(), "layers"), LineOf(p.Raw("layers")),
                p.source().file);

  // Links: in-layer, then cross-layer.
  std::set<std::pair<int, int>> link_set;
  std::vector<Link> links;
  auto add_link = [&](int a, int b, LinkKind kind) {
    auto key = std::make_pair(std::min(a, b), std::max(a, b));
    if (link_set.insert(key).second) links.push_back(Link{key.first, key.second, kind, false});
  };
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const Params& lp = layer_params[l];
    const YAML::Node spec = lp.Raw("links");
    const auto& rs = layers[l].robots;
    if (spec.IsScalar() && spec.Scalar() == "complete") {
      for (std::size_t a = 0; a < rs.size(); ++a)
        for (std::size_t b = a + 1; b < rs.size(); ++b) add_link(rs[a], rs[b], LinkKind::kInLayer);
    } else if (!(spec.IsScalar() && spec.Scalar() == "none")) {
      auto pairs = ParsePairs(lp, "links", spec, [&](const std::string& sub, const YAML::Node& node) {
        return ResolveInLayer(lp, sub, node, layers[l], ids);
      });
      for (auto [a, b] : pairs) add_link(a, b, LinkKind::kInLayer);
    }
  }
  Params cross = p.Child("cross_layer");
  const YAML::Node cross_spec = cross.Raw("links");
  std::vector<int> layer_of(n);
  for (std::size_t l = 0; l < layers.size(); ++l)
    for (int r : layers[l].robots) layer_of[r] = static_cast<int>(l);
  if (cross_spec.IsScalar() && cross_spec.Scalar() == "complete") {
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        if (layer_of[a] != layer_of[b]) add_link(a, b, LinkKind::kCrossLayer);
  } else if (!(cross_spec.IsScalar() && cross_spec.Scalar() == "none")) {
    auto pairs = ParsePairs(cross, "links", cross_spec, [&](const std::string& sub, const YAML::Node& node) {
      return ResolveId(cross, sub, node, ids);
    });
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      auto [a, b] = pairs[k];
      if (layer_of[a] == layer_of[b])
        throw cross.ErrorAt(JoinPath("links", static_cast<int>(k)), cross_spec[k],
                            ids[a] + " and " + ids[b] + " are in the same layer: list it under that layer's links");
      add_link(a, b, LinkKind::kCrossLayer);
    }
  }
  const double cross_min = cross.GetDouble("min_distance");

  // Protected links.
  const YAML::Node prot = p.Raw("protected_links");
  if (prot.IsSequence() && prot.size() > 0) {
    auto pairs = ParsePairs(p, "protected_links", prot, [&](const std::string& sub, const YAML::Node& node) {
      return ResolveId(p, sub, node, ids);
    });
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      auto key = std::make_pair(std::min(pairs[k].first, pairs[k].second),
                                std::max(pairs[k].first, pairs[k].second));
      bool found = false;
      for (auto& link : links)
        if (link.i == key.first && link.j == key.second) link.is_protected = found = true;
      if (!found)
        throw p.ErrorAt(JoinPath("protected_links", static_cast<int>(k)), prot[k],
                        "there is no link between " + ids[key.first] + " and " + ids[key.second]);
    }
  } else if (!prot.IsSequence()) {
    throw p.Error("protected_links", "expected a list of pairs [id, id]");
  }

  // Initial positions must respect the minimum distances.
  double reach = cross_min;
  for (const Layer& layer : layers) reach = std::max(reach, layer.min_distance);
  const auto rho_of = [&](int a, int b) {
    return layer_of[a] == layer_of[b] ? layers[layer_of[a]].min_distance : cross_min;
  };
  if (const auto pair = FirstTooClosePair(x, reach, rho_of)) {
    const auto [a, b] = *pair;
    const double rho = rho_of(a, b);
    const double d = (x.row(a) - x.row(b)).norm();
    const int l = layer_of[b];
    const int k = static_cast<int>(std::find(layers[l].robots.begin(), layers[l].robots.end(), b) -
                                   layers[l].robots.begin());
    const std::string what = layer_of[a] == layer_of[b] ? "the layer's min_distance"
                                                        : "cross_layer.min_distance";
    throw layer_params[l].ErrorAt(
        JoinPath("robots", k), layer_params[l].Raw("robots")[k],
        "robot " + ids[b] + " at " + FormatPoint(x.row(b)) + " is " + std::to_string(d) +
            " from " + ids[a] + " at " + FormatPoint(x.row(a)) + ", closer than " + what + " " +
            std::to_string(rho));
  }
  if (links.empty()) throw p.Error("layers", "the network has no links");

  auto model = std::make_shared<Model>(layers, ids, x, links, cross_min, weight);
  return std::make_unique<MasGame>(model);
}

}  // namespace gig::mas
