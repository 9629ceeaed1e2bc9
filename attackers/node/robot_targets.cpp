#include "robot_targets.h"

#include <algorithm>

#include "gig/text.h"

namespace gig::mas {

std::vector<int> RobotTargets::Candidates(const std::vector<int>& present) const {
  std::vector<int> out;
  for (int r : present)
    if (allowed[static_cast<std::size_t>(r)]) out.push_back(r);
  return out;
}

int RobotTargets::count() const {
  return static_cast<int>(std::count(allowed.begin(), allowed.end(), true));
}

void AddRobotTargetParams(Schema& schema) {
  schema.ListOfScalars("layers", ParamType::kString,
                       "only robots of these layers may be removed (default: every layer)");
  schema.Any("robots", "which robots may be removed: all | none | [id, ...]")
      .DefaultNode(YAML::Node("all"));
  schema.ListOfScalars("protected_robots", ParamType::kString,
                       "robots that are never removed (hardened or guarded)");
}

namespace {

int RobotAt(const Params& params, const std::string& key, std::size_t k, const YAML::Node& id,
            const Model& model) {
  const int r = id.IsScalar() ? model.FindRobot(id.Scalar()) : -1;
  if (r < 0)
    throw params.ErrorAt(JoinPath(key, static_cast<int>(k)), id,
                         "no robot '" + (id.IsScalar() ? Printable(id.Scalar()) : std::string("?")) +
                             "' (robot ids are <layer>.<k>, e.g. " + model.robot_ids()[0] + ")");
  return r;
}

}  // namespace

RobotTargets ParseRobotTargets(const Params& params, const Model& model) {
  const int n = model.num_robots();
  std::vector<bool> in_layers(static_cast<std::size_t>(n), true);
  if (params.Has("layers")) {
    in_layers.assign(static_cast<std::size_t>(n), false);
    const YAML::Node layers = params.Raw("layers");
    if (layers.size() == 0) throw params.Error("layers", "expected at least one layer name");
    for (std::size_t k = 0; k < layers.size(); ++k) {
      const int l = model.FindLayer(layers[k].Scalar());
      if (l < 0) {
        std::string names;
        for (const Layer& layer : model.layers()) names += (names.empty() ? "" : ", ") + layer.name;
        throw params.ErrorAt(JoinPath("layers", static_cast<int>(k)), layers[k],
                             "no layer '" + Printable(layers[k].Scalar()) + "' (layers: " + names + ")");
      }
      for (int r : model.layers()[static_cast<std::size_t>(l)].robots) in_layers[static_cast<std::size_t>(r)] = true;
    }
  }
  RobotTargets t;
  t.allowed = in_layers;
  const YAML::Node robots = params.Raw("robots");
  if (robots.IsScalar()) {
    const std::string word = robots.Scalar();
    if (word == "none") t.allowed.assign(static_cast<std::size_t>(n), false);
    else if (word != "all")
      throw params.Error("robots", "expected all, none or a list of robot ids, got \"" + Printable(word) + "\"");
  } else if (robots.IsSequence()) {
    if (robots.size() == 0) throw params.Error("robots", "expected at least one robot id (or none)");
    t.allowed.assign(static_cast<std::size_t>(n), false);
    for (std::size_t k = 0; k < robots.size(); ++k) {
      const int r = RobotAt(params, "robots", k, robots[k], model);
      if (!in_layers[static_cast<std::size_t>(r)])
        throw params.ErrorAt(JoinPath("robots", static_cast<int>(k)), robots[k],
                             "robot " + model.robot_ids()[static_cast<std::size_t>(r)] +
                                 " is not in the layers given in 'layers'");
      t.allowed[static_cast<std::size_t>(r)] = true;
    }
  } else {
    throw params.Error("robots", "expected all, none or a list of robot ids");
  }
  if (params.Has("protected_robots")) {
    const YAML::Node guarded = params.Raw("protected_robots");
    for (std::size_t k = 0; k < guarded.size(); ++k) {
      const int r = RobotAt(params, "protected_robots", k, guarded[k], model);
      if (robots.IsSequence() && t.allowed[static_cast<std::size_t>(r)])
        throw params.ErrorAt(JoinPath("protected_robots", static_cast<int>(k)), guarded[k],
                             "robot " + model.robot_ids()[static_cast<std::size_t>(r)] +
                                 " is listed in 'robots' too: a protected robot is never removed");
      t.allowed[static_cast<std::size_t>(r)] = false;
      t.protected_robots.push_back(r);
    }
    std::sort(t.protected_robots.begin(), t.protected_robots.end());
    t.protected_robots.erase(std::unique(t.protected_robots.begin(), t.protected_robots.end()),
                             t.protected_robots.end());
  }
  return t;
}

}  // namespace gig::mas
