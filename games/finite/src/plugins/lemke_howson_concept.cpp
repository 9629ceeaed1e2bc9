#include "lemke_howson_concept.h"

#include <cmath>

#include "equilibrium_step.h"
#include "gig/finite/lemke_howson.h"
#include "gig/finite/memory_plan.h"
#include "gig/text.h"

namespace gig::finite {
namespace {

// Two runs reached the same equilibrium when no probability differs by more
// than this (Lemke–Howson ends exactly at a vertex, up to rounding).
constexpr double kSameEquilibrium = 1e-9;

bool Same(const BimatrixEquilibrium& a, const BimatrixEquilibrium& b) {
  return (a.row - b.row).lpNorm<Eigen::Infinity>() <= kSameEquilibrium &&
         (a.column - b.column).lpNorm<Eigen::Infinity>() <= kSameEquilibrium;
}

// "<player>.<action>" of label k.
std::string LabelName(const NamedGame& g, int k) {
  const int m = g.game.num_actions(0);
  return k < m ? g.players[0] + "." + g.actions[0][k] : g.players[1] + "." + g.actions[1][k - m];
}

}  // namespace

RunOutcome LemkeHowsonConcept::Run(std::vector<PlayerNode>& players, State& state, Solver&,
                                   const EventSchedule& events, RunObserver& observer) {
  return EquilibriumStep(*game_, "lemke-howson", players, state, events, observer, [&] {
    const NamedGame& g = game_->named();
    const Eigen::MatrixXd a = g.game.RowPayoffs(), b = g.game.ColumnPayoffs();
    std::vector<BimatrixEquilibrium> distinct;
    std::vector<Json> reached_by;
    Json runs = Json::array();
    for (int label : labels_) {
      const LemkeHowsonResult result = LemkeHowson(a, b, label);
      std::size_t index = 0;
      while (index < distinct.size() && !Same(distinct[index], result.equilibrium)) ++index;
      if (index == distinct.size()) {
        distinct.push_back(result.equilibrium);
        reached_by.push_back(Json::array());
      }
      reached_by[index].push_back(label);
      runs.push_back(Json{{"label", label},
                          {"drops", LabelName(g, label)},
                          {"pivots", result.pivots},
                          {"equilibrium", index}});
    }
    EquilibriumFinding f;
    Json list = Json::array();
    for (std::size_t i = 0; i < distinct.size(); ++i) {
      Json e = EquilibriumJson(g, distinct[i]);
      e["labels"] = reached_by[i];
      list.push_back(e);
    }
    f.first_details["runs"] = runs;
    f.first_details["equilibria"] = list;
    f.every_details["equilibria_found"] = distinct.size();
    if (!distinct.empty()) f.chosen = distinct.front();
    f.method = "Lemke–Howson pivoting (no solver)";
    return f;
  });
}

Schema LemkeHowsonConcept::ParamSchema() {
  Schema s;
  s.ListOfScalars("labels", ParamType::kInt,
                  "the labels to drop, one run each: 0..m−1 the row player's actions, m..m+n−1 "
                  "the column player's ([]: every label)")
      .DefaultNode(YAML::Load("[]"))
      .Min(0);
  return s;
}

std::unique_ptr<PluginObject> LemkeHowsonConcept::Create(const CreateContext& ctx) {
  const FiniteGame& game = RequireFinite(ctx, "lemke-howson");
  const NamedGame& g = game.named();
  if (g.players.size() != 2)
    throw ConfigError(JoinPath(ctx.params.path(), "concept"),
                      "lemke-howson follows paths of two-player games; this game has " +
                          std::to_string(g.players.size()) + " players",
                      LineOf(ctx.params.node()["concept"]), ctx.params.source().file);
  const int labels = g.game.num_actions(0) + g.game.num_actions(1);
  std::vector<int> chosen;
  const std::vector<double> given = ctx.params.GetNumberList("labels");
  const YAML::Node list = ctx.params.node()["labels"];
  for (std::size_t i = 0; i < given.size(); ++i) {
    if (given[i] >= labels)
      throw ctx.params.ErrorAt("labels[" + std::to_string(i) + "]", list[i],
                               "expected a label below " + std::to_string(labels) + " (0.." +
                                   std::to_string(g.game.num_actions(0) - 1) + " " + g.players[0] +
                                   "'s actions, then " + g.players[1] + "'s), got " +
                                   std::to_string(static_cast<int>(given[i])));
    chosen.push_back(static_cast<int>(given[i]));
  }
  if (chosen.empty())
    for (int k = 0; k < labels; ++k) chosen.push_back(k);
  RequireConceptMemory(ctx, LemkeHowsonMemory(g.game.num_actions(0), g.game.num_actions(1)));
  return std::make_unique<LemkeHowsonConcept>(
      std::static_pointer_cast<const FiniteGame>(ctx.game), std::move(chosen));
}

}  // namespace gig::finite
