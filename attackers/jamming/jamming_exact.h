// The exact jamming attacker (plugin "jamming-exact", paper problem Q_Aᵏ):
// cuts the ψ links of its target set that minimise λ₂ of what remains.
// Protected links are never cut.
//
// Parameters: budget (ψ), targets (all | cross-layer | in-layer | [[id, id], ...]),
// search (branch-and-bound | enumerate). Both searches return the same cut:
// ties (equal λ₂ to 1e-12 relative) go to the lexicographically first subset
// of link indices. Branch and bound (bounds in docs/model.md §1a) is
// warm-started by the greedy cut; evaluations = its dense eigen-solves.
#pragma once

#include "jamming_attacker.h"

namespace gig::mas {

class ExactJammer : public JammingAttacker {
 public:
  ExactJammer(std::shared_ptr<const Model> model, int budget, TargetSpec targets,
              CutSearch search = CutSearch::kBranchAndBound);

  AttackResponse BestResponseGiven(const Eigen::VectorXd& link_weights) const override;
  CutResult Solve(const Eigen::VectorXd& link_weights) const;
  CutSearch search() const { return search_; }

  static Schema ParamSchema();
  static std::unique_ptr<PluginObject> Create(const CreateContext& ctx);

 private:
  CutSearch search_;
};

const char* ToString(CutSearch search);

}  // namespace gig::mas
