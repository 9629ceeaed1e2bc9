// The greedy jamming attackers (paper §6.A):
//   "jamming-greedy"            cuts the ψ links with the largest wᵢⱼ(uᵢ − uⱼ)²
//                               for one Fiedler vector u of the intact network
//                               (the links that most lower the Rayleigh bound
//                               uᵀLᵉu ≥ λ₂(Lᵉ)); 2 eigen-solves.
//   "jamming-greedy-iterative"  cuts one such link at a time, recomputing u
//                               after each cut; ψ + 1 eigen-solves.
// Ties in the score go to the lower link index. Parameters: budget, targets
// (as jamming-exact), report_gap: also compute the exact attack (branch and
// bound) and record its value, its cut and the gap (greedy − exact ≥ 0) in the
// response's details.
#pragma once

#include "jamming_attacker.h"

namespace gig::mas {

class GreedyJammer : public JammingAttacker {
 public:
  GreedyJammer(std::shared_ptr<const Model> model, int budget, TargetSpec targets, bool iterative,
               bool report_gap);

  AttackResponse BestResponseOn(const CutGraph& graph) const override;
  // A heuristic: its cut need not be the worst one.
  FollowerProperties Properties() const override {
    FollowerProperties p = JammingAttacker::Properties();
    p.exact = false;
    return p;
  }

  static Schema ParamSchema();
  static std::unique_ptr<PluginObject> CreateOneShot(const CreateContext& ctx);
  static std::unique_ptr<PluginObject> CreateIterative(const CreateContext& ctx);

 private:
  bool iterative_;
  bool report_gap_;
};

}  // namespace gig::mas
