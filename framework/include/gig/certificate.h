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
//
// The verdict: a player's gain is bounded by max(εᵢ, epsilon_upper) (the
// program's optimum bounds every deviation it may make, e.g. every move of
// at most max_move), taken relative to the magnitude of its value
// (relative_gain); the state is certified when every player's gain is
// computed exactly and none exceeds CertificateOptions::epsilon.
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
  // The verdict's threshold: the largest gain a player may have, as a
  // fraction of its value, for the state to be certified an equilibrium.
  // 1e-3: three orders above the certificate's own resolution (`tolerance`)
  // and two below the gain of a first step (docs/model.md §13).
  double epsilon = 1e-3;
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
