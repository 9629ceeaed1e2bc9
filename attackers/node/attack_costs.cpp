#include "attack_costs.h"

#include <memory>

namespace gig::mas {

void AddCostParams(Schema& schema) {
  auto costs = std::make_shared<Schema>();
  costs->Double("per_link", "cost of cutting a link in a layer").Default(1.0).Min(0.0);
  costs->Double("cross_layer", "cost of cutting a link between layers (default: per_link)").Min(0.0);
  costs->Double("per_length", "cost per unit of a link's length, added to its cost").Default(0.0).Min(0.0);
  costs->Double("per_robot", "cost of removing a robot").Default(1.0).Min(0.0);
  schema.Object("costs", costs, "what each attacked item costs (the budget is their total)")
      // Every cost with a default, written out: the snippet and the echo
      // show the costs the attacker uses (cross_layer: per_link's).
      .DefaultNode(YAML::Load("{per_link: 1, per_length: 0, per_robot: 1}"));
}

AttackCosts ParseCosts(const Params& params, bool links, bool robots) {
  const Params c = params.Child("costs");
  AttackCosts out;
  out.per_link = c.GetDouble("per_link");
  out.cross_layer = c.Has("cross_layer") ? c.GetDouble("cross_layer") : out.per_link;
  out.per_length = c.GetDouble("per_length");
  out.per_robot = c.GetDouble("per_robot");
  const std::string free_item = " would cost 0 (with per_length 0): the attacker could take every one; "
                                "give a cost > 0";
  if (links && out.per_length == 0.0) {
    if (out.per_link == 0.0) throw c.Error("per_link", "a link in a layer" + free_item);
    if (out.cross_layer == 0.0)
      throw c.Error(c.Has("cross_layer") ? "cross_layer" : "per_link", "a link between layers" + free_item);
  }
  if (robots && out.per_robot == 0.0)
    throw c.Error("per_robot", "a robot would cost 0: the attacker could remove every one; give a cost > 0");
  return out;
}

}  // namespace gig::mas
