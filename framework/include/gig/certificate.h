// The certificate of a state (`gig verify`, `verify: true`): how far it is
// from a meta-equilibrium. For each player i, alone, the gain of its best
// deviation, solved from scratch with its follower's replies checked:
//
//   εᵢ = (robust value of its best response) − (its robust value now),
//
// both under the player's own formulation (the state its program
// anticipates, gig::AnticipationModel), and the same two values in the true
// state after the move (true_value_*). NashConv = Σ εᵢ, ε = max εᵢ. Computed
// through the roles only: the player's gig::CertifiableValue, its subgame
// concept, its follower (exact, enumerated where its action set is small).
// See docs/model.md, "The certificate".
#pragma once

#include <string>

#include "gig/engine.h"
#include "gig/registry.h"

namespace gig {

struct CertificateOptions {
  // Relative tolerance (to max(1, |value|)) for a closed working set and for
  // the follower's reply agreeing with enumeration.
  double tolerance = 1e-6;
  // A follower's action set is enumerated (an independent check of its
  // reply) when it has at most this many actions; 0: never.
  long enumerate_up_to = 100000;
};

// The certificate of `state` for the players of `composition` (fresh
// objects: no warm start is carried over). The JSON object recorded as
// run.json's `certificate`.
Json Certify(Composition& composition, const State& state, const CertificateOptions& options);

// The certificate of a recorded run: composes its config as run, restores
// the state of its last step (the game's gig::StateFromRecord) and certifies
// it. `run` is untrusted: a ConfigError names `name` and the key path.
Json CertifyRun(const Registry& registry, const Json& run, const std::string& name,
                const CertificateOptions& options);

}  // namespace gig
