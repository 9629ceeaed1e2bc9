#include "target_set.h"

#include <algorithm>

#include "gig/text.h"

namespace gig::mas {

TargetSpec TargetSpec::List(std::vector<int> links) {
  TargetSpec t(TargetSet::kList);
  std::sort(links.begin(), links.end());
  links.erase(std::unique(links.begin(), links.end()), links.end());
  t.links = std::move(links);
  return t;
}

std::vector<int> TargetSpec::Candidates(const Model& model, const Eigen::VectorXd& w,
                                        const std::vector<bool>& is_protected) const {
  std::vector<int> out;
  auto protected_link = [&](int k) {
    return is_protected.empty() ? model.links()[k].is_protected
                                : static_cast<bool>(is_protected[static_cast<std::size_t>(k)]);
  };
  auto usable = [&](int k) { return !protected_link(k) && w(k) > 0.0; };
  if (set == TargetSet::kList) {
    for (int k : links)
      if (usable(k)) out.push_back(k);
    return out;
  }
  for (int k = 0; k < static_cast<int>(model.links().size()); ++k) {
    const LinkKind kind = model.links()[k].kind;
    if (set == TargetSet::kCrossLayer && kind != LinkKind::kCrossLayer) continue;
    if (set == TargetSet::kInLayer && kind != LinkKind::kInLayer) continue;
    if (usable(k)) out.push_back(k);
  }
  return out;
}

std::string TargetSpec::Describe() const {
  switch (set) {
    case TargetSet::kAll:
      return "all";
    case TargetSet::kCrossLayer:
      return "cross-layer";
    case TargetSet::kInLayer:
      return "in-layer";
    case TargetSet::kList:
      return "the " + std::to_string(links.size()) + " listed links";
  }
  return "";
}

void AddTargetsParam(Schema& schema) {
  schema
      .Any("targets",
           "𝒜: which links it may cut: all | cross-layer | in-layer | [[id, id], ...] "
           "(protected links never)")
      .DefaultNode(YAML::Node("all"));
}

TargetSpec ParseTargets(const Params& params, const std::string& key, const Model& model) {
  const YAML::Node node = params.Raw(key);
  const std::string expected =
      "expected all, cross-layer, in-layer or a list of links [[id, id], ...]";
  if (node.IsScalar()) {
    const std::string word = node.Scalar();
    if (word == "all") return TargetSpec(TargetSet::kAll);
    if (word == "cross-layer") return TargetSpec(TargetSet::kCrossLayer);
    if (word == "in-layer") return TargetSpec(TargetSet::kInLayer);
    throw params.Error(key, expected + ", got \"" + Printable(word) + "\"");
  }
  if (!node.IsSequence()) throw params.Error(key, expected);
  if (node.size() == 0) throw params.Error(key, "expected at least one link [id, id]");
  const auto& ids = model.robot_ids();
  std::vector<int> links;
  for (std::size_t k = 0; k < node.size(); ++k) {
    const std::string sub = JoinPath(key, static_cast<int>(k));
    const YAML::Node pair = node[k];
    if (!pair.IsSequence() || pair.size() != 2)
      throw params.ErrorAt(sub, pair, "expected a link [id, id]");
    int ends[2];
    for (int e = 0; e < 2; ++e) {
      const YAML::Node id = pair[e];
      ends[e] = id.IsScalar() ? model.FindRobot(id.Scalar()) : -1;
      if (ends[e] < 0)
        throw params.ErrorAt(JoinPath(sub, e), id,
                             "no robot '" + (id.IsScalar() ? Printable(id.Scalar()) : std::string("?")) +
                                 "' (robot ids are <layer>.<k>, e.g. " + ids[0] + ")");
    }
    const int link = ends[0] == ends[1] ? -1 : model.FindLink(ends[0], ends[1]);
    if (link < 0)
      throw params.ErrorAt(sub, pair,
                           "there is no link between " + ids[ends[0]] + " and " + ids[ends[1]]);
    if (model.links()[link].is_protected)
      throw params.ErrorAt(sub, pair,
                           "the link " + ids[ends[0]] + "–" + ids[ends[1]] +
                               " is protected (model.protected_links): no attacker may cut it");
    links.push_back(link);
  }
  return TargetSpec::List(std::move(links));
}

}  // namespace gig::mas
