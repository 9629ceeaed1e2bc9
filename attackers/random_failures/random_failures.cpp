#include "random_failures.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "gig/mas/attack.h"
#include "failure_scenarios.h"
#include "gig/mas/network.h"
#include "monte_carlo_interval.h"

namespace gig::mas {

RandomFailures::RandomFailures(std::shared_ptr<const Model> model, RandomFailuresOptions options)
    : model_(std::move(model)), options_(std::move(options)) {}

FollowerProperties RandomFailures::Properties() const {
  FollowerProperties p;
  p.finite_actions = false;
  p.minimises_leader_value = false;
  p.exact = options_.targets.MostCandidates(*model_) <= options_.exact_up_to;
  p.action = AttackDeclaration(options_.targets.of == FailingItems::kLinks,
                               options_.targets.of == FailingItems::kRobots);
  p.action.value_rule = "";  // a risk measure over patterns: its own value
  return p;
}

std::string RandomFailures::OutcomeWords() const {
  auto number = [](double v) {
    std::ostringstream o;
    o << v;
    return o.str();
  };
  const std::string under = std::string("under random ") +
                            (options_.targets.of == FailingItems::kLinks ? "link" : "robot") +
                            " failures (p = " + number(options_.p) + ")";
  const std::string percent = number(100 * options_.alpha) + " %";
  switch (options_.measure) {
    case RiskMeasure::kQuantile: return "at its lower " + percent + " quantile " + under;
    case RiskMeasure::kCvar: return "as the mean of its worst " + percent + " (CVaR) " + under;
    case RiskMeasure::kExpected: break;
  }
  return "expected " + under;
}

std::shared_ptr<const NetworkAttack> RandomFailures::ActionOf(const std::vector<int>& failed) const {
  Json description = Json::array();
  const auto& ids = model_->robot_ids();
  if (options_.targets.of == FailingItems::kLinks) {
    for (int k : failed) {
      const Link& l = model_->links()[static_cast<std::size_t>(k)];
      description.push_back({ids[static_cast<std::size_t>(l.i)], ids[static_cast<std::size_t>(l.j)]});
    }
    return std::make_shared<LinkCut>(failed, description);
  }
  // As the robot attackers' actions are recorded: {"robots": [id, ...]}.
  for (int r : failed) description.push_back(ids[static_cast<std::size_t>(r)]);
  return std::make_shared<NetworkAttack>(std::vector<int>{}, failed,
                                         Json{{"robots", description}});
}

FailureDistribution RandomFailures::Distribution(const State& state) const {
  const NetworkOf network = StateNetwork(*model_, AsMas(state));
  FailureDistribution d;
  d.items = options_.targets.Candidates(*model_, network);
  const bool links = options_.targets.of == FailingItems::kLinks;
  const PatternValue value = [&](const std::vector<int>& failed) {
    return links ? Lambda2AfterAttack(*model_, network, failed, {})
                 : Lambda2AfterAttack(*model_, network, {}, failed);
  };
  d.enumerated = static_cast<int>(d.items.size()) <= options_.exact_up_to;
  d.patterns = d.enumerated ? EveryPattern(d.items, options_.p, value)
                            : SampledPatterns(d.items, options_.p, options_.samples,
                                              options_.seed, value);
  return d;
}

namespace {

std::vector<WeightedValue> Outcomes(const FailurePatterns& patterns) {
  std::vector<WeightedValue> out;
  out.reserve(patterns.patterns.size());
  for (const FailurePattern& p : patterns.patterns) out.push_back({p.value, p.weight});
  return out;
}

Json IntervalJson(const Interval& i) {
  return Json::array({i.lower, std::isfinite(i.upper) ? Json(i.upper) : Json(nullptr)});
}

}  // namespace

FollowerResponse RandomFailures::BestResponse(const State& state) const {
  const FailureDistribution d = Distribution(state);
  const std::vector<WeightedValue> outcomes = Outcomes(d.patterns);
  const RiskMeasure measure = options_.measure;
  FollowerResponse r;
  r.evaluations = d.patterns.evaluations;
  r.details = Json::object();
  r.details["measure"] = ToString(measure);
  if (measure != RiskMeasure::kExpected) r.details["alpha"] = options_.alpha;
  r.details["of"] = options_.targets.of == FailingItems::kLinks ? "links" : "robots";
  r.details["p"] = options_.p;
  r.details["items"] = d.items.size();
  r.details["method"] = d.enumerated ? "enumeration" : "monte-carlo";
  r.details["eigen_solves"] = d.patterns.evaluations;

  std::size_t at_quantile = 0;
  if (measure != RiskMeasure::kExpected) at_quantile = QuantileIndex(outcomes, options_.alpha);
  switch (measure) {
    case RiskMeasure::kExpected:
      r.value = Expectation(outcomes);
      break;
    case RiskMeasure::kQuantile: {
      const FailurePattern& p = d.patterns.patterns[at_quantile];
      r.value = p.value;
      r.action = ActionOf(p.failed);
      if (d.enumerated) r.details["pattern_probability"] = p.weight;
      break;
    }
    case RiskMeasure::kCvar:
      r.value = LowerTailMean(outcomes, options_.alpha);
      r.details["quantile"] = d.patterns.patterns[at_quantile].value;
      break;
  }
  if (d.enumerated) {
    r.details["patterns"] = d.patterns.patterns.size();
    return r;
  }
  r.details["samples"] = options_.samples;
  r.details["seed"] = options_.seed;
  r.details["confidence"] = options_.confidence;
  std::vector<double> samples;
  samples.reserve(d.patterns.patterns.size());
  for (const FailurePattern& p : d.patterns.patterns) samples.push_back(p.value);
  Interval interval;
  switch (measure) {
    case RiskMeasure::kExpected:
      interval = MeanInterval(samples, options_.confidence);
      break;
    case RiskMeasure::kQuantile:
      std::sort(samples.begin(), samples.end());
      interval = QuantileInterval(samples, options_.alpha, options_.confidence, 0.0);
      break;
    case RiskMeasure::kCvar:
      std::sort(samples.begin(), samples.end());
      interval = TailMeanInterval(samples, options_.alpha, options_.confidence, 0.0);
      break;
  }
  r.details["interval"] = IntervalJson(interval);
  if (measure == RiskMeasure::kExpected) r.details["standard_error"] = interval.standard_error;
  return r;
}

Schema RandomFailures::ParamSchema() {
  Schema s;
  s.Double("p", "the probability that each item fails, independently of the others")
      .Required()
      .Min(0.0)
      .Max(1.0);
  AddFailureTargetParams(s);
  s.Enum("measure", {"expected", "quantile", "cvar"},
         "the follower's value: the expected λ₂ after the failures, its lower α-quantile, or its "
         "CVaR (the mean of the worst α fraction)")
      .Default("expected");
  s.Double("alpha", "measure: quantile or cvar: the tail's probability α; default 0.05")
      .Min(0.0, /*exclusive=*/true)
      .Max(1.0);
  s.Int("exact_up_to",
        "enumerate all 2^m failure patterns when at most this many items may fail; above, Monte "
        "Carlo")
      .Default(16)
      .Min(0)
      .Max(24);
  s.Int("samples", "Monte Carlo: the number of failure patterns drawn").Default(1000).Min(2);
  s.Int("seed", "Monte Carlo: the seed of the draws (the same draws at every state)")
      .Default(1)
      .Min(0);
  s.Double("confidence", "Monte Carlo: the level of the interval recorded with the estimate")
      .Default(0.95)
      .Min(0.0, /*exclusive=*/true)
      .Max(0.999999);
  return s;
}

std::unique_ptr<PluginObject> RandomFailures::Create(const CreateContext& ctx) {
  const MasGame& game = AsMasGame(ctx.game, "random-failures");
  const Params& params = ctx.params;
  RandomFailuresOptions o;
  o.targets = ParseFailureTargets(params, game.model());
  o.p = params.GetDouble("p");
  const std::string measure = params.GetString("measure");
  o.measure = measure == "quantile" ? RiskMeasure::kQuantile
              : measure == "cvar"   ? RiskMeasure::kCvar
                                    : RiskMeasure::kExpected;
  if (params.Has("alpha")) {
    if (o.measure == RiskMeasure::kExpected)
      throw params.Error("alpha", "alpha applies to measure: quantile or cvar (the measure is expected)");
    o.alpha = params.GetDouble("alpha");
  }
  o.exact_up_to = params.GetInt("exact_up_to");
  o.samples = params.GetInt("samples");
  o.seed = static_cast<std::uint64_t>(params.GetInt("seed"));
  o.confidence = params.GetDouble("confidence");
  // A leader anticipates the expectation or CVaR by the sample-average
  // program (failure_scenarios.h); the quantile is refused where it is asked.
  const bool anticipated = params.path().find("anticipates") != std::string::npos;
  if (anticipated && o.measure == RiskMeasure::kQuantile)
    throw params.Error(
        "measure", "measure: quantile cannot be anticipated: the α-quantile of λ₂ over the "
                   "failure patterns is not concave in the operator's move (its program would "
                   "not be convex); anticipate measure: expected or cvar (the mean of the worst "
                   "α, concave: docs/model.md §21), and keep the quantile for assess or compare");
  if (o.measure == RiskMeasure::kQuantile)
    return std::make_unique<RandomFailures>(game.shared_model(), std::move(o));
  return std::make_unique<RandomFailuresWithScenarios>(game.shared_model(), std::move(o), anticipated);
}

}  // namespace gig::mas
