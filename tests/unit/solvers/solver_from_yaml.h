// Solver plugins made from YAML through the registry of the built plugins,
// as `gig run` makes them: shared by the solver tests that go through the
// plugin boundary.
#pragma once

#include <memory>
#include <string>

#include "gig/config.h"
#include "gig/registry.h"
#include "gig/slot.h"
#include "gig/solver.h"

namespace gig::testing_solvers {

// The registry of every plugin found on the default search path, discovered once.
inline const Registry& Plugins() {
  static Registry* registry = [] {
    auto* r = new Registry();
    r->Discover();
    return r;
  }();
  return *registry;
}

// The solver the `solver:` section of `yaml` names.
inline std::shared_ptr<Solver> SolverFromYaml(const std::string& yaml) {
  Document doc = LoadDocumentString(yaml, "<test>");
  SlotSection slot = ValidateSlot(Plugins(), kind::kSolver, doc.root["solver"], "solver", doc.source);
  return CreateFromSlot<Solver>(Plugins(), kind::kSolver, slot, nullptr);
}

}  // namespace gig::testing_solvers
