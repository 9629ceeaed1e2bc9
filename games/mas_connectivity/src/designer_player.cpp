#include "designer_player.h"

#include <algorithm>
#include <cmath>

#include "gig/error.h"
#include "gig/mas/network.h"
#include "gig/slot.h"
#include "gig/text.h"

namespace gig::mas {

namespace {

// C(n, k) as a double (exact while it is below 2^53, far above the cap).
double BinomialAsDouble(int n, int k) {
  double c = 1.0;
  for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
  return std::round(c);
}

// `links:` as model link indices, ascending: all = every link the model does
// not protect; a list names links by their robots' ids.
std::vector<int> ParseCandidates(const Params& p, const Model& model) {
  const YAML::Node node = p.Raw("links");
  const auto& ids = model.robot_ids();
  std::vector<int> out;
  if (node.IsScalar() && node.Scalar() == "all") {
    for (int k = 0; k < static_cast<int>(model.links().size()); ++k)
      if (!model.links()[k].is_protected) out.push_back(k);
    return out;
  }
  if (!node.IsSequence())
    throw p.Error("links", "expected all or a list of links [[id, id], ...]");
  if (node.size() == 0) throw p.Error("links", "expected at least one link [id, id]");
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string sub = JoinPath("links", static_cast<int>(i));
    const YAML::Node pair = node[i];
    if (!pair.IsSequence() || pair.size() != 2) throw p.ErrorAt(sub, pair, "expected a link [id, id]");
    int ends[2];
    for (int e = 0; e < 2; ++e) {
      const YAML::Node id = pair[e];
      ends[e] = id.IsScalar() ? model.FindRobot(id.Scalar()) : -1;
      if (ends[e] < 0)
        throw p.ErrorAt(JoinPath(sub, e), id,
                        "no robot '" + (id.IsScalar() ? Printable(id.Scalar()) : std::string("?")) +
                            "' (robot ids are <layer>.<k>, e.g. " + ids[0] + ")");
    }
    const int link = ends[0] == ends[1] ? -1 : model.FindLink(ends[0], ends[1]);
    if (link < 0)
      throw p.ErrorAt(sub, pair, "there is no link between " + ids[ends[0]] + " and " + ids[ends[1]]);
    if (model.links()[link].is_protected)
      throw p.ErrorAt(sub, pair, "the link " + ids[ends[0]] + "–" + ids[ends[1]] +
                                     " is already protected (model.protected_links)");
    if (std::find(out.begin(), out.end(), link) != out.end())
      throw p.ErrorAt(sub, pair, "the link " + ids[ends[0]] + "–" + ids[ends[1]] + " is listed twice");
    out.push_back(link);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

DesignerPlayer::DesignerPlayer(std::shared_ptr<const Game> game, std::vector<int> candidates,
                               int protect, std::shared_ptr<Follower> assess)
    : game_(std::move(game)),
      mas_(AsMasGame(game_, "mas-designer")),
      candidates_(std::move(candidates)),
      protect_(protect),
      assess_(std::move(assess)) {}

PlayerProperties DesignerPlayer::Properties() const {
  PlayerProperties p;
  p.anticipates_action_sets = false;
  p.anticipates_reactions = false;
  return p;
}

std::shared_ptr<const LinkProtection> DesignerPlayer::ProtectionMove(const std::set<int>& links) const {
  Json names = Json::array();
  for (int k : links) names.push_back(mas_.LinkName(k));
  return std::make_shared<LinkProtection>(links, Json{{"protect", names}});
}

std::vector<std::shared_ptr<const Move>> DesignerPlayer::Decisions(const State& /*state*/) const {
  // A mask with `protect` leading ones, permuted downwards: the subsets in
  // lexicographic order of their (ascending) link indices.
  std::vector<bool> chosen(candidates_.size(), false);
  std::fill(chosen.begin(), chosen.begin() + protect_, true);
  std::vector<std::shared_ptr<const Move>> out;
  do {
    std::set<int> links;
    for (std::size_t i = 0; i < candidates_.size(); ++i)
      if (chosen[i]) links.insert(candidates_[i]);
    out.push_back(ProtectionMove(links));
  } while (std::prev_permutation(chosen.begin(), chosen.end()));
  return out;
}

double DesignerPlayer::ValueAt(const State& state, const FollowerResponse* reply) const {
  return reply ? reply->value : assess_->BestResponse(state).value;
}

Response DesignerPlayer::BestResponse(const State& state,
                                      const std::vector<std::shared_ptr<const Action>>& /*anticipated*/,
                                      Solver& /*solver: none needed*/) {
  const FollowerResponse reply = assess_->BestResponse(state);
  Response r;
  r.value = reply.value;
  r.solve.status = SolveStatus::kOptimal;
  if (reply.action) r.details["cut"] = reply.action->ToJson();
  return r;  // no move: stay
}

Schema DesignerPlayer::ParamSchema() {
  Schema s;
  s.Int("protect", "k: how many links it protects beyond model.protected_links").Default(1).Min(1);
  s.Any("links", "its candidates: all (every link the model does not protect) or [[id, id], ...]")
      .Default("all");
  s.Slot("assess", kind::kFollower,
         "the attacker whose best response values a state (λ₂ after its cut, the state's "
         "protected links honoured): {plugin: jamming-exact, budget: 1, ...}")
      .Required();
  return s;
}

std::unique_ptr<PluginObject> DesignerPlayer::Create(const CreateContext& ctx) {
  const MasGame& game = AsMasGame(ctx.game, "mas-designer");
  if (!ctx.registry) throw PluginError("mas-designer needs the registry to create its attacker");
  const Params& p = ctx.params;
  std::vector<int> candidates = ParseCandidates(p, game.model());
  const int protect = p.GetInt("protect");
  const int m = static_cast<int>(candidates.size());
  if (protect > m)
    throw p.Error("protect", "expected an integer ≤ " + std::to_string(m) +
                                 " (its candidate links, key links), got " + std::to_string(protect));
  if (BinomialAsDouble(m, protect) > kMaxDesignerDecisions)
    throw p.Error("protect", "C(" + std::to_string(m) + ", " + std::to_string(protect) +
                                 ") decisions are more than the 1000000 it may list: protect fewer "
                                 "links or list fewer candidates in 'links'");
  SlotSection slot = ValidateSlot(*ctx.registry, kind::kFollower, p.Raw("assess"),
                                  JoinPath(p.path(), "assess"), p.source());
  auto assess = CreateFromSlot<Follower>(*ctx.registry, kind::kFollower, slot, ctx.game);
  // Its value is the leader's λ₂ after the follower's reply: an adversary's.
  if (!assess->Properties().minimises_leader_value)
    throw p.Error("assess", "'" + slot.spec->name +
                                "' is a follower but not an attacker (one that minimises λ₂); "
                                "name an attacker, e.g. jamming-exact");
  return std::make_unique<DesignerPlayer>(ctx.game, std::move(candidates), protect,
                                          std::move(assess));
}

}  // namespace gig::mas
