#include "jamming_greedy.h"

namespace gig::mas {

GreedyJammer::GreedyJammer(std::shared_ptr<const Model> model, int budget, TargetSpec targets,
                           bool iterative, bool report_gap)
    : JammingAttacker(std::move(model), budget, std::move(targets)),
      iterative_(iterative),
      report_gap_(report_gap) {}

AttackResponse GreedyJammer::BestResponseGiven(const Eigen::VectorXd& w) const {
  const CutGraph g = GraphGiven(w);
  const CutResult cut = iterative_ ? IterativeGreedyCut(g, budget()) : GreedyCut(g, budget());
  AttackResponse r = Respond(cut, iterative_ ? "greedy, iterative" : "greedy");
  if (report_gap_) {
    const CutResult exact = ExactCut(g, budget(), CutSearch::kBranchAndBound);
    r.details["exact_value"] = exact.value;
    r.details["exact_cut"] = MakeCut(exact.links)->ToJson();
    r.details["exact_eigen_solves"] = exact.eigen_solves;
    r.details["gap"] = cut.value - exact.value;
  }
  return r;
}

Schema GreedyJammer::ParamSchema() {
  Schema s;
  AddJammingParams(s);
  s.Bool("report_gap", "also compute the exact attack and record the gap to it").Default(false);
  return s;
}

namespace {
std::unique_ptr<PluginObject> CreateGreedy(const CreateContext& ctx, bool iterative) {
  const MasGame& game =
      AsMasGame(ctx.game, iterative ? "jamming-greedy-iterative" : "jamming-greedy");
  JammingParams p = ParseJammingParams(ctx, game);
  return std::make_unique<GreedyJammer>(game.shared_model(), p.budget, std::move(p.targets),
                                        iterative, ctx.params.GetBool("report_gap"));
}
}  // namespace

std::unique_ptr<PluginObject> GreedyJammer::CreateOneShot(const CreateContext& ctx) {
  return CreateGreedy(ctx, false);
}
std::unique_ptr<PluginObject> GreedyJammer::CreateIterative(const CreateContext& ctx) {
  return CreateGreedy(ctx, true);
}

}  // namespace gig::mas
