#include "gig/mas/state.h"

#include "gig/error.h"

namespace gig::mas {

double MasState::DistanceTo(const State& other) const {
  const auto& o = AsMas(other).positions();
  if (o.rows() != positions_.rows()) return std::numeric_limits<double>::infinity();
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

LinkCut::~LinkCut() = default;

void Displacement::ApplyTo(State& state) const {
  auto& x = AsMas(state).positions();
  for (size_t k = 0; k < robots_.size(); ++k) x.row(robots_[k]) += deltas_.row(k);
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
