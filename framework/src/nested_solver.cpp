#include "gig/nested_solver.h"

#include "gig/error.h"
#include "gig/registry.h"
#include "gig/slot.h"

namespace gig {

std::shared_ptr<ConicSolver> CreateNestedConicSolver(const CreateContext& ctx, const std::string& key,
                                                     const std::string& self,
                                                     const std::string& what_to_name, std::string* name) {
  if (ctx.registry == nullptr) throw PluginError(self + " needs the registry to create its solvers");
  const Params& p = ctx.params;
  SlotSection slot =
      ValidateSlot(*ctx.registry, kind::kSolver, p.Raw(key), JoinPath(p.path(), key), p.source());
  if (slot.spec->name == self) throw p.Error(key, "must name a solver other than '" + self + "'");
  *name = slot.spec->name;
  auto conic = std::dynamic_pointer_cast<ConicSolver>(
      CreateFromSlot<Solver>(*ctx.registry, kind::kSolver, slot, nullptr));
  if (!conic) throw p.Error(key, "'" + slot.spec->name + "' is not a conic solver (" + what_to_name + ")");
  return conic;
}

}  // namespace gig
