#include "gig/mas/state.h"

#include <limits>

#include "gig/error.h"

namespace gig::mas {

double MasState::DistanceTo(const State& other) const {
  const MasState& m = AsMas(other);
  const auto& o = m.positions();
  // A changed network is a different state however close the positions are.
  if (o.rows() != positions_.rows() || m.jammed_ != jammed_ || m.failed_ != failed_ ||
      m.pinned_ != pinned_ || m.hardened_ != hardened_)
    return std::numeric_limits<double>::infinity();
  return (o - positions_).cwiseAbs().maxCoeff();
}

const MasState& AsMas(const State& state) {
  auto* s = dynamic_cast<const MasState*>(&state);
  if (!s) throw Error("a state of another game was given to a MAS connectivity plugin");
  return *s;
}

MasState& AsMas(State& state) {
  auto* s = dynamic_cast<MasState*>(&state);
  if (!s) throw Error("a state of another game was given to a MAS connectivity plugin");
  return *s;
}

NetworkAttack::~NetworkAttack() = default;
LinkCut::~LinkCut() = default;

void LinkProtection::ApplyTo(State& state) const { AsMas(state).hardened() = links_; }

void Displacement::ApplyTo(State& state) const {
  MasState& s = AsMas(state);
  auto& x = s.positions();
  for (size_t k = 0; k < robots_.size(); ++k)
    if (s.Movable(robots_[k])) x.row(robots_[k]) += deltas_.row(k);
}

double Displacement::Size() const {
  return deltas_.size() == 0 ? 0.0 : deltas_.cwiseAbs().maxCoeff();
}

std::shared_ptr<const Move> Displacement::Scaled(double factor) const {
  return std::make_shared<Displacement>(robots_, deltas_ * factor, ids_);
}

Json Displacement::ToJson() const {
  Json j = Json::object();
  for (size_t k = 0; k < robots_.size(); ++k)
    j[ids_[k]] = {deltas_(k, 0), deltas_(k, 1), deltas_(k, 2)};
  return j;
}

}  // namespace gig::mas
