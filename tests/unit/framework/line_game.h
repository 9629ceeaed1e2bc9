// A toy game for the dynamics tests: coordinates on a line (the state) and
// shifts of one coordinate (a move), so that every step of a run can be
// worked out by hand.
#pragma once

#include <cmath>
#include <memory>
#include <vector>

#include "gig/game.h"

namespace gig::testing {

class Line : public State {
 public:
  explicit Line(std::vector<double> v) : v(std::move(v)) {}
  std::unique_ptr<State> Clone() const override { return std::make_unique<Line>(*this); }
  double DistanceTo(const State& other) const override {
    const auto& o = dynamic_cast<const Line&>(other).v;
    double d = 0;
    for (size_t i = 0; i < v.size(); ++i) d = std::max(d, std::abs(v[i] - o[i]));
    return d;
  }
  std::vector<double> v;
};

class Shift : public Move, public ScalableMove {
 public:
  Shift(int i, double d) : i_(i), d_(d) {}
  void ApplyTo(State& s) const override { dynamic_cast<Line&>(s).v[i_] += d_; }
  double Size() const override { return std::abs(d_); }
  Json ToJson() const override { return Json{{"delta", d_}}; }
  std::shared_ptr<const Move> Scaled(double f) const override {
    return std::make_shared<Shift>(i_, d_ * f);
  }
  double delta() const { return d_; }

 private:
  int i_;
  double d_;
};

}  // namespace gig::testing
