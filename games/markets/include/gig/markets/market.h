// The market model shared by the market game, its firms and its followers:
// a homogeneous good with linear inverse demand P(Q) = a − bQ, Q the total
// quantity, and firms with constant marginal costs cᵢ (profit (P − cᵢ) qᵢ).
// The state is the vector of quantities; a firm's move sets its quantity.
// See docs/markets.md for the equilibria and their closed forms.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gig/game.h"

namespace gig::markets {

struct Firm {
  std::string name;
  double cost = 0.0;      // cᵢ, marginal cost
  double quantity = 0.0;  // initial quantity
};

struct MarketModel {
  double a = 0.0;  // demand intercept
  double b = 1.0;  // demand slope (> 0)
  std::vector<Firm> firms;

  int FirmIndex(const std::string& name) const;  // -1 when there is none
  double Price(double total_quantity) const { return a - b * total_quantity; }
};

class MarketState : public State {
 public:
  explicit MarketState(std::vector<double> quantities) : quantities_(std::move(quantities)) {}
  std::unique_ptr<State> Clone() const override;
  double DistanceTo(const State& other) const override;  // ∞-norm of quantity changes

  const std::vector<double>& quantities() const { return quantities_; }
  double quantity(int firm) const { return quantities_.at(firm); }
  void set_quantity(int firm, double q) { quantities_.at(firm) = q; }
  double Total() const;
  // Σ qⱼ over every firm but those listed.
  double TotalExcept(int firm, int other = -1) const;

 private:
  std::vector<double> quantities_;
};

// A firm sets its quantity (from `from`, as seen when it decided, to `to`).
class QuantityMove : public Move {
 public:
  QuantityMove(int firm, std::string name, double from, double to)
      : firm_(firm), name_(std::move(name)), from_(from), to_(to) {}
  void ApplyTo(State& state) const override;
  double Size() const override;
  Json ToJson() const override;
  double quantity() const { return to_; }

 private:
  int firm_;
  std::string name_;
  double from_;
  double to_;
};

// A follower's quantity as an action (what it would produce).
class QuantityAction : public Action {
 public:
  QuantityAction(std::string firm, double quantity) : firm_(std::move(firm)), quantity_(quantity) {}
  Json ToJson() const override { return Json{{"firm", firm_}, {"quantity", quantity_}}; }
  double quantity() const { return quantity_; }

 private:
  std::string firm_;
  double quantity_;
};

// A follower's reaction (gig::ReactionFunction): follower `firm` best-responds to the
// others' total, so, with everyone but its leader L held fixed, its quantity
// solves its first-order condition a − c_F − b(Q₋ + q_L) − 2b q_F = 0, Q₋ the
// total of the firms other than F and L (valid while q_F > 0).
class FollowerReaction : public Action {
 public:
  FollowerReaction(int firm, std::string name) : firm_(firm), name_(std::move(name)) {}
  Json ToJson() const override { return Json{{"reaction_of", name_}}; }
  int firm() const { return firm_; }
  const std::string& name() const { return name_; }

 private:
  int firm_;
  std::string name_;
};

// The best response of firm i to the others' total R: argmax_{q ≥ 0} (a − b(R + q) − cᵢ) q
// = max(0, (a − cᵢ − bR)/(2b)). Closed form, used for recording only.
double BestResponseQuantity(const MarketModel& model, int firm, double others_total);

}  // namespace gig::markets
