// What a Python follower class declares about its actions, as a C++ attacker
// does (FollowerProperties::action, gig/mas/attack.h), by class attributes:
//   action_items  what an action holds: ["links"] (the default), ["robots"]
//                 or ["links", "robots"];
//   value_rule    "remaining-network" (the default: gig computes λ₂ of the
//                 network that remains, removed robots gone) or None (its
//                 own: best_response returns "value", never recomputed).
#pragma once

#include <string>

#include "gig/follower.h"
#include "python_class.h"

namespace gig::python {

// Read from the class; a ConfigError at `path`, `line` naming the attribute
// for anything else. Takes the GIL.
ActionDeclaration DeclaredAction(const PythonClass& cls, const std::string& path, int line);

// The jammer's declaration: links valued by the remaining network.
bool IsLinkDefault(const ActionDeclaration& declaration);

}  // namespace gig::python
