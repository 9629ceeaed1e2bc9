// The `markets` generator: a random linear market (inverse demand
// P = a − bQ, constant marginal costs) and its Nash game among the firms, as a
// complete config of the market game (docs/config.md, "gig generate").
//   gig generate markets --firms 4 --leaders 1 --seed 3
#pragma once

#include <memory>
#include <string>

#include "gig/generator.h"
#include "gig/plugin.h"

namespace gig::markets::gen {

inline constexpr int kMaxFirms = 1000;

struct MarketPlan {
  int firms = 3;
  double a_lo = 50, a_hi = 150;        // demand intercept a, drawn in [lo, hi]
  double b_lo = 0.5, b_hi = 2;         // demand slope b
  double cost_lo = 0.05, cost_hi = 0.5;  // marginal costs, as fractions of a
  int leaders = 0;
  int max_steps = 300;
  double tolerance = 1e-10;
};

class MarketGenerator : public Generator {
 public:
  static Schema ParamSchema();
  static std::unique_ptr<PluginObject> Create(const CreateContext& ctx);
  explicit MarketGenerator(MarketPlan plan) : plan_(plan) {}
  Json Generate(std::uint64_t seed) const override;

 private:
  MarketPlan plan_;
};

}  // namespace gig::markets::gen
