// The exact jamming attacker (plugin "jamming-exact", paper problem Q_Aᵏ):
// cuts the ψ links of its target set that minimise λ₂ of what remains, found
// by enumerating every ψ-subset. Protected links are never cut.
//
// Parameters: budget (ψ), targets (all | cross-layer | in-layer).
// Ties (equal λ₂ to 1e-12 relative) go to the lexicographically first subset
// of link indices, so results are deterministic.
#pragma once

#include "gig/attacker.h"
#include "gig/mas/mas_game.h"
#include "gig/plugin.h"

namespace gig::mas {

enum class TargetSet { kAll, kCrossLayer, kInLayer };

class ExactJammer : public Attacker {
 public:
  ExactJammer(std::shared_ptr<const Model> model, int budget, TargetSet targets);

  std::vector<std::shared_ptr<const Action>> Actions(const State& state) const override;
  AttackResponse BestResponse(const State& state) const override;
  double ValueAfter(const State& state, const Action& action) const override;

  // The links this attacker may cut at `positions` (weight > 0, not
  // protected, in the target set), ascending.
  std::vector<int> Targets(const Eigen::MatrixXd& positions) const;
  int budget() const { return budget_; }

  static Schema ParamSchema();
  static std::unique_ptr<PluginObject> Create(const CreateContext& ctx);

 private:
  std::vector<int> TargetsGiven(const Eigen::VectorXd& link_weights) const;
  std::shared_ptr<const LinkCut> MakeCut(const std::vector<int>& links) const;
  std::shared_ptr<const Model> model_;
  int budget_;
  TargetSet targets_;
};

// Calls visit(subset) for every k-subset of `items`, in lexicographic order.
template <typename Visit>
void ForEachSubset(const std::vector<int>& items, int k, Visit visit) {
  const int n = static_cast<int>(items.size());
  if (k > n || k < 0) return;
  std::vector<int> idx(k);
  for (int i = 0; i < k; ++i) idx[i] = i;
  std::vector<int> subset(k);
  while (true) {
    for (int i = 0; i < k; ++i) subset[i] = items[idx[i]];
    visit(subset);
    int i = k - 1;
    while (i >= 0 && idx[i] == n - k + i) --i;
    if (i < 0) return;
    ++idx[i];
    for (int j = i + 1; j < k; ++j) idx[j] = idx[j - 1] + 1;
  }
}

}  // namespace gig::mas
