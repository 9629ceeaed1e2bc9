#include "failure_targets.h"

#include <set>

#include "gig/text.h"

namespace gig::mas {

std::vector<int> FailureTargets::Candidates(const Model& model, const NetworkOf& network) const {
  if (of == FailingItems::kLinks) {
    // Removed links have weight 0 in the network: never candidates.
    return links.Candidates(model, network.weights, network.is_protected);
  }
  std::vector<int> out;
  for (int r : network.alive)
    if (robot_may_fail[static_cast<std::size_t>(r)]) out.push_back(r);
  return out;
}

int FailureTargets::MostCandidates(const Model& model) const {
  if (of == FailingItems::kRobots) {
    int n = 0;
    for (bool b : robot_may_fail) n += b ? 1 : 0;
    return n;
  }
  // Every link of the set counts (weights may become > 0 at any state).
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(model.links().size()));
  return static_cast<int>(links.Candidates(model, ones).size());
}

std::string FailureTargets::Describe(const Model& model) const {
  if (of == FailingItems::kLinks) return "links (" + links.Describe() + ")";
  return "robots (" + std::to_string(MostCandidates(model)) + " of " +
         std::to_string(model.num_robots()) + ")";
}

void AddFailureTargetParams(Schema& schema) {
  schema.Enum("of", {"links", "robots"}, "what fails: each link, or each robot, independently")
      .Default("links");
  schema.Any("targets",
             "of: links: which links may fail: all | cross-layer | in-layer | [[id, id], ...] "
             "(protected links never); default all");
  schema.Any("layers", "of: robots: the layers whose robots may fail, [name, ...]; default every layer");
  schema.Any("protected_robots", "of: robots: robots that never fail, [id, ...]; default none");
}

namespace {

std::vector<bool> RobotsOfLayers(const Params& params, const Model& model) {
  std::vector<bool> out(static_cast<std::size_t>(model.num_robots()), true);
  if (!params.Has("layers")) return out;
  const YAML::Node node = params.Raw("layers");
  if (!node.IsSequence() || node.size() == 0)
    throw params.Error("layers", "expected a non-empty list of layer names [name, ...]");
  out.assign(out.size(), false);
  for (std::size_t k = 0; k < node.size(); ++k) {
    const YAML::Node name = node[k];
    const int layer = name.IsScalar() ? model.FindLayer(name.Scalar()) : -1;
    if (layer < 0) {
      std::string known;
      for (const Layer& l : model.layers()) known += (known.empty() ? "" : ", ") + l.name;
      throw params.ErrorAt(JoinPath("layers", static_cast<int>(k)), name,
                           "no layer '" + (name.IsScalar() ? Printable(name.Scalar()) : "?") +
                               "' (layers: " + known + ")");
    }
    for (int r : model.layers()[static_cast<std::size_t>(layer)].robots)
      out[static_cast<std::size_t>(r)] = true;
  }
  return out;
}

}  // namespace

FailureTargets ParseFailureTargets(const Params& params, const Model& model) {
  FailureTargets t;
  t.of = params.GetString("of") == "robots" ? FailingItems::kRobots : FailingItems::kLinks;
  if (t.of == FailingItems::kLinks) {
    for (const char* key : {"layers", "protected_robots"})
      if (params.Has(key))
        throw params.Error(key, std::string(key) + " applies to of: robots (of links, use targets)");
    if (params.Has("targets")) t.links = ParseTargets(params, "targets", model);
    return t;
  }
  if (params.Has("targets"))
    throw params.Error("targets",
                       "targets applies to of: links (of robots, use layers and protected_robots)");
  t.robot_may_fail = RobotsOfLayers(params, model);
  if (params.Has("protected_robots")) {
    const YAML::Node node = params.Raw("protected_robots");
    if (!node.IsSequence())
      throw params.Error("protected_robots", "expected a list of robot ids [id, ...]");
    std::set<int> seen;
    for (std::size_t k = 0; k < node.size(); ++k) {
      const YAML::Node id = node[k];
      const std::string sub = JoinPath("protected_robots", static_cast<int>(k));
      const int r = id.IsScalar() ? model.FindRobot(id.Scalar()) : -1;
      if (r < 0)
        throw params.ErrorAt(sub, id,
                             "no robot '" + (id.IsScalar() ? Printable(id.Scalar()) : "?") +
                                 "' (robot ids are <layer>.<k>, e.g. " + model.robot_ids()[0] + ")");
      if (!seen.insert(r).second)
        throw params.ErrorAt(sub, id, "robot " + model.robot_ids()[static_cast<std::size_t>(r)] +
                                          " is listed twice");
      t.robot_may_fail[static_cast<std::size_t>(r)] = false;
    }
  }
  return t;
}

}  // namespace gig::mas
