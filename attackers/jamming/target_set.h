// The attacker's action set 𝒜: which links of the network it may cut.
//
// `targets:` is one of
//   all | cross-layer | in-layer     every link of that kind, or
//   [[id, id], ...]                  an explicit list of links by robot id.
// Protected links are never targets (listing one of the model's is an error;
// one a designer hardened in the state is skipped while it is), and a link of
// weight 0 (possible with `cutoff_beyond_c2`) is not a candidate while its
// weight is 0: cutting it would change nothing.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "gig/mas/model.h"
#include "gig/params.h"

namespace gig::mas {

enum class TargetSet { kAll, kCrossLayer, kInLayer, kList };

struct TargetSpec {
  TargetSpec(TargetSet s = TargetSet::kAll) : set(s) {}  // NOLINT: a set is a spec
  static TargetSpec List(std::vector<int> links);

  // The links that may be cut given the link weights: in the set, not
  // protected, weight > 0; ascending link indices. `is_protected` is per
  // model link, the state's protected set (NetworkOf::is_protected); empty:
  // the model's protected_links.
  std::vector<int> Candidates(const Model& model, const Eigen::VectorXd& weights,
                              const std::vector<bool>& is_protected = {}) const;
  // "all", "cross-layer", "in-layer" or "the 3 listed links", for messages.
  std::string Describe() const;

  TargetSet set;
  std::vector<int> links;  // kList: ascending, unique, none protected
};

// The `targets` key's schema entry and parser (errors name the key path and
// line: an unknown word, an unknown robot id, a pair that is not a link, a
// protected link, an empty list).
void AddTargetsParam(Schema& schema);
TargetSpec ParseTargets(const Params& params, const std::string& key, const Model& model);

}  // namespace gig::mas
