#include "market_generator.h"

#include <cmath>

#include "gig/seeded_random.h"

namespace gig::markets::gen {

namespace {

// Drawn numbers are rounded to steps of 10⁻⁴, so that the file is short
// (k / 10⁴ is the double nearest that decimal, and prints as it).
constexpr double kScale = 1e4;
constexpr double kStep = 1 / kScale;

double Rounded(double v) { return std::round(v * kScale) / kScale; }

// A range [lo, hi] from a two-number list, lo ≤ hi, both within the bounds.
std::pair<double, double> Range(const Params& p, const std::string& key) {
  const std::vector<double> v = p.GetNumberList(key);
  if (v.size() != 2 || v[0] > v[1])
    throw p.Error(key, "expected a range [lo, hi] with lo ≤ hi");
  return {v[0], v[1]};
}

std::string FirmName(int i) { return "F" + std::to_string(i + 1); }

}  // namespace

Schema MarketGenerator::ParamSchema() {
  Schema s;
  s.Int("firms", "how many firms (F1, F2, …), each a market-firm player").Default(3).Min(1).Max(kMaxFirms);
  s.NumberList("a", "the range [lo, hi] the demand intercept a is drawn from (> 0)")
      .DefaultNode(YAML::Load("[50, 150]"))
      .Min(0.0, true)
      .Max(1e6);
  s.NumberList("b", "the range [lo, hi] the demand slope b is drawn from (> 0)")
      .DefaultNode(YAML::Load("[0.5, 2]"))
      .Min(0.0, true)
      .Max(1e6);
  s.NumberList("cost", "the range [lo, hi] each firm's marginal cost is drawn from, as a fraction of a (in [0, 1))")
      .DefaultNode(YAML::Load("[0.05, 0.5]"))
      .Min(0.0)
      .Max(0.999);
  s.Int("leaders", "Stackelberg leaders: firm F(2i−1) anticipates the reaction of firm F(2i), i = 1 … leaders")
      .Default(0)
      .Min(0);
  s.Int("max_steps", "the most steps of the run").Default(300).Min(1).Max(1e6);
  s.Double("tolerance", "κ: the run stops when no quantity moves more than this").Default(1e-10).Min(0.0);
  return s;
}

std::unique_ptr<PluginObject> MarketGenerator::Create(const CreateContext& ctx) {
  const Params& p = ctx.params;
  MarketPlan plan;
  plan.firms = p.GetInt("firms");
  std::tie(plan.a_lo, plan.a_hi) = Range(p, "a");
  std::tie(plan.b_lo, plan.b_hi) = Range(p, "b");
  std::tie(plan.cost_lo, plan.cost_hi) = Range(p, "cost");
  plan.leaders = p.GetInt("leaders");
  if (2 * plan.leaders > plan.firms)
    throw p.Error("leaders", "each leader needs a follower firm of its own: at most " +
                                 std::to_string(plan.firms / 2) + " leaders for " +
                                 std::to_string(plan.firms) + " firms, got " + std::to_string(plan.leaders));
  plan.max_steps = p.GetInt("max_steps");
  plan.tolerance = p.GetDouble("tolerance");
  return std::make_unique<MarketGenerator>(plan);
}

Json MarketGenerator::Generate(std::uint64_t seed) const {
  SeededEngine engine(seed);
  const double a = Rounded(UniformReal(engine, plan_.a_lo, plan_.a_hi));
  const double b = std::max(Rounded(UniformReal(engine, plan_.b_lo, plan_.b_hi)), kStep);
  Json firms = Json::array();
  for (int i = 0; i < plan_.firms; ++i) {
    // Below a, as the market requires (a cost ≥ a leaves no positive output).
    const double cost = std::min(Rounded(a * UniformReal(engine, plan_.cost_lo, plan_.cost_hi)), a - kStep);
    firms.push_back(Json{{"name", FirmName(i)}, {"cost", cost}});
  }
  Json players = Json::array();
  for (int i = 0; i < plan_.firms; ++i) {
    Json player{{"name", FirmName(i)}, {"plugin", "market-firm"}};
    if (i % 2 == 0 && i / 2 < plan_.leaders)
      player["anticipates"] = Json{{"concept", "stackelberg"},
                                   {"anticipation", "reaction"},
                                   {"follower", Json{{"plugin", "market-follower"}, {"firm", FirmName(i + 1)}}}};
    players.push_back(player);
  }
  return Json{{"model", Json{{"game", "market"}, {"a", a}, {"b", b}, {"firms", firms}}},
              {"game", Json{{"concept", "nash"},
                            {"schedule", Json{{"order", "sequential"},
                                              {"tolerance", plan_.tolerance},
                                              {"max_steps", plan_.max_steps}}},
                            {"players", players}}},
              {"solver", Json{{"plugin", "ipopt"}}}};
}

}  // namespace gig::markets::gen
