// The market model shared by the market game, its firms and its followers:
// a homogeneous good with linear inverse demand P(Q) = a − bQ, Q the total
// quantity, and firms with constant marginal costs cᵢ (profit (P − cᵢ) qᵢ).
// The state is the vector of quantities and a per-unit tax t on every firm
// (0 unless a regulator sets it; negative: a subsidy), so that firm i's
// margin is P − cᵢ − t. A firm's move sets its quantity, the regulator's the
// tax. See docs/markets.md for the equilibria and their closed forms.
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

class MarketState;

// `state` as the market's, or an Error "<who>: given a state of another game".
const MarketState& AsMarketState(const State& state, const std::string& who);

// What firm i pays per unit: its cost and the tax, cᵢ + t.
double UnitCost(const MarketModel& model, const MarketState& state, int firm);

// Total welfare, consumer surplus + profits + tax revenue (the tax is a
// transfer): bQ²/2 + Σ (P − cᵢ − t) qᵢ + tQ = aQ − bQ²/2 − Σ cᵢ qᵢ.
double Welfare(const MarketModel& model, const MarketState& state);

class MarketState : public State {
 public:
  explicit MarketState(std::vector<double> quantities, double tax = 0.0)
      : quantities_(std::move(quantities)), tax_(tax) {}
  std::unique_ptr<State> Clone() const override;
  double DistanceTo(const State& other) const override;  // ∞-norm of quantity and tax changes

  const std::vector<double>& quantities() const { return quantities_; }
  double quantity(int firm) const { return quantities_.at(firm); }
  void set_quantity(int firm, double q) { quantities_.at(firm) = q; }
  double Total() const;
  // Σ qⱼ over every firm but those listed.
  double TotalExcept(int firm, int other = -1) const;
  double tax() const { return tax_; }
  void set_tax(double t) { tax_ = t; }

 private:
  std::vector<double> quantities_;
  double tax_;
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

// The regulator sets the per-unit tax (from `from`, as seen when it decided, to `to`).
class TaxMove : public Move {
 public:
  TaxMove(double from, double to) : from_(from), to_(to) {}
  void ApplyTo(State& state) const override;
  double Size() const override;
  Json ToJson() const override;
  double tax() const { return to_; }

 private:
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

// The best response of firm i to the others' total R under the tax t:
// argmax_{q ≥ 0} (a − b(R + q) − cᵢ − t) q = max(0, (a − cᵢ − t − bR)/(2b)).
// Closed form, used for recording and certificates only.
double BestResponseQuantity(const MarketModel& model, int firm, double others_total, double tax);

}  // namespace gig::markets
