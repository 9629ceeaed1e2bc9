#include "jamming_exact.h"

#include <algorithm>

namespace gig::mas {

const char* ToString(CutSearch search) {
  return search == CutSearch::kEnumerate ? "enumerate" : "branch-and-bound";
}

ExactJammer::ExactJammer(std::shared_ptr<const Model> model, int budget, TargetSpec targets,
                         CutSearch search)
    : JammingAttacker(std::move(model), budget, std::move(targets)), search_(search) {}

CutResult ExactJammer::Solve(const Eigen::VectorXd& w) const {
  return ExactCut(GraphGiven(w), budget(), search_);
}

std::vector<int> ExactJammer::HintFor(const CutGraph& g) const {
  std::vector<int> last;
  {
    std::lock_guard<std::mutex> lock(last_mutex_);
    last = last_cut_;
  }
  if (g.model_link.empty()) return last;
  std::vector<int> hint;
  for (int k : last) {
    const auto it = std::find(g.model_link.begin(), g.model_link.end(), k);
    if (it == g.model_link.end()) return {};
    hint.push_back(static_cast<int>(it - g.model_link.begin()));
  }
  return hint;
}

AttackResponse ExactJammer::BestResponseOn(const CutGraph& graph) const {
  CutGraph g = graph;
  if (search_ == CutSearch::kBranchAndBound) g.hint = HintFor(graph);
  const CutResult cut = ExactCut(g, budget(), search_);
  {
    std::lock_guard<std::mutex> lock(last_mutex_);
    last_cut_ = ModelLinks(g, cut.links);
  }
  AttackResponse r = Respond(g, cut, std::string("exact, ") + ToString(search_));
  r.details["subsets"] = cut.subsets;
  r.details["subsets_evaluated"] = cut.subsets_evaluated;
  if (search_ == CutSearch::kBranchAndBound) {
    r.details["subsets_pruned"] = cut.subsets_pruned;
    r.details["bound_evaluations"] = cut.bound_evaluations;
  }
  return r;
}

Schema ExactJammer::ParamSchema() {
  Schema s;
  AddJammingParams(s);
  s.Enum("search", {"branch-and-bound", "enumerate"},
         "how the best cut is found: branch and bound with spectral bounds, or every ψ-subset")
      .Default("branch-and-bound");
  return s;
}

std::unique_ptr<PluginObject> ExactJammer::Create(const CreateContext& ctx) {
  const MasGame& game = AsMasGame(ctx.game, "jamming-exact");
  JammingParams p = ParseJammingParams(ctx, game);
  const CutSearch search = ctx.params.GetString("search") == "enumerate"
                               ? CutSearch::kEnumerate
                               : CutSearch::kBranchAndBound;
  return std::make_unique<ExactJammer>(game.shared_model(), p.budget, std::move(p.targets), search);
}

}  // namespace gig::mas
