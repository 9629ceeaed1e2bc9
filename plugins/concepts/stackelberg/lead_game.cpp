#include "stackelberg/lead_game.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "gig/error.h"
#include "gig/game_node.h"
#include "gig/leader_decisions.h"
#include "gig/subgame_decision.h"

namespace gig::concepts {
namespace {

// One candidate decision and the subgame's play after it.
struct Candidate {
  std::shared_ptr<const Move> decision;
  SubgamePlay play;  // the subgame's dynamics from the state after the decision
  double value = -std::numeric_limits<double>::infinity();
  bool ok = false;  // the play had no solver failure and the value is finite
  Json starts;      // pessimistic, optimistic: each start's {value, converged}
};

class Plays {
 public:
  Plays(const PlayerNode& leader, const State& state, const LeadOptions& options)
      : leader_(leader), state_(state), options_(options), parts_(ControlledBy(*leader.follower_game)) {}

  Candidate Play(std::shared_ptr<const Move> decision) {
    std::unique_ptr<State> start = state_.Clone();
    if (decision) decision->ApplyTo(*start);
    Candidate c;
    c.decision = std::move(decision);
    c.play = PlaySubgame(*leader_.follower_game, *start);
    ++count_;
    const std::optional<double> v = ValueOf(c.play);
    if (options_.selection == Selection::kDynamics) {
      c.ok = v.has_value();
      if (c.ok) c.value = *v;
      return c;
    }
    // More ends: the subgame from perturbations of its players' parts.
    struct End {
      double value;
      bool converged;
    };
    std::vector<End> ends;
    c.starts = Json::array();
    const auto add = [&](const SubgamePlay& play, const std::optional<double>& value) {
      c.starts.push_back(Json{{"value", value ? Json(*value) : Json(nullptr)},
                              {"converged", play.outcome.converged}});
      if (value) ends.push_back({*value, play.outcome.converged});
    };
    add(c.play, v);
    for (int k = 1; k <= options_.starts; ++k) {
      const std::unique_ptr<State> perturbed = leader_.follower_game->perturbation->PerturbedState(
          *start, parts_, options_.seed + static_cast<std::uint64_t>(k), options_.scale);
      const SubgamePlay play = PlaySubgame(*leader_.follower_game, *perturbed);
      ++count_;
      add(play, ValueOf(play));
    }
    const bool any_converged =
        std::any_of(ends.begin(), ends.end(), [](const End& e) { return e.converged; });
    for (const End& e : ends) {
      if (any_converged && !e.converged) continue;
      const bool better = options_.selection == Selection::kPessimistic ? e.value < c.value : e.value > c.value;
      if (!c.ok || better) c.value = e.value;
      c.ok = true;
    }
    return c;
  }
  int count() const { return count_; }

 private:
  // The leader's value where a play ended (none after a solver failure).
  std::optional<double> ValueOf(const SubgamePlay& play) const {
    if (play.outcome.solver_failures > 0) return std::nullopt;
    const double v = leader_.certifiable->ValueAt(*play.state, nullptr);
    if (!std::isfinite(v)) return std::nullopt;
    return v;
  }

  const PlayerNode& leader_;
  const State& state_;
  const LeadOptions& options_;
  std::vector<std::string> parts_;
  int count_ = 0;
};

// `c` beats `best` by more than the tolerance (relative to max(1, |best|)).
bool Beats(const Candidate& c, const std::optional<Candidate>& best, double tolerance) {
  if (!c.ok) return false;
  if (!best || !best->ok) return true;
  return c.value > best->value + tolerance * std::max(1.0, std::abs(best->value));
}

std::optional<Candidate> Enumerate(const PlayerNode& leader, const State& state, Plays& plays,
                                   double tolerance, Json& record) {
  const std::vector<std::shared_ptr<const Move>> decisions = leader.finite_decisions->Decisions(state);
  std::optional<Candidate> best;
  Json values = Json::array();
  if (decisions.empty()) {  // nothing to decide: the subgame is played as it stands
    best = plays.Play(nullptr);
    values.push_back(best->ok ? Json(best->value) : Json(nullptr));
    record["chosen"] = nullptr;
  }
  for (std::size_t i = 0; i < decisions.size(); ++i) {
    Candidate c = plays.Play(decisions[i]);
    values.push_back(c.ok ? Json(c.value) : Json(nullptr));
    if (Beats(c, best, tolerance)) {
      best = std::move(c);
      record["chosen"] = i;
    }
  }
  record["candidates"] = decisions.size();
  if (values.size() <= 1000) record["values"] = std::move(values);
  return best;
}

std::vector<double> CheckedPoint(const std::vector<double>& x, const ContinuousDecisions::Box& box,
                                 const std::string& what) {
  if (box.lower.size() != box.upper.size() || x.size() != box.lower.size())
    throw Error("the leader's continuous decision has inconsistent sizes (" + what + ")");
  std::vector<double> y = x;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(box.lower[i]) || !std::isfinite(box.upper[i]) || box.lower[i] > box.upper[i])
      throw Error("the leader's continuous decision has a bad box at coordinate " +
                  std::to_string(i) + " (expected finite lower <= upper)");
    if (!std::isfinite(y[i])) throw Error("the leader's current decision is not finite");
    y[i] = std::clamp(y[i], box.lower[i], box.upper[i]);
  }
  return y;
}

std::optional<Candidate> Search(const PlayerNode& leader, const State& state, Plays& plays,
                                const LeadOptions& o, Json& record) {
  const ContinuousDecisions& d = *leader.continuous_decisions;
  const ContinuousDecisions::Box box = d.Bounds(state);
  std::vector<double> x = CheckedPoint(d.Current(state), box, "current");
  const auto at = [&](const std::vector<double>& point) { return plays.Play(d.MoveTo(state, point)); };
  std::optional<Candidate> best = at(x);
  int rounds = 0;
  std::vector<double> spacing(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) spacing[i] = 0.05 * (box.upper[i] - box.lower[i]);
  for (bool moved = true; moved && rounds < o.max_rounds;) {
    ++rounds;
    moved = false;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double lo = box.lower[i], hi = box.upper[i], width = hi - lo;
      if (width <= 0.0) continue;
      const double h = std::min(spacing[i], width / 2.0);
      const double c = std::clamp(x[i], lo + h, hi - h);
      const auto with = [&](double t) {
        std::vector<double> p = x;
        p[i] = t;
        return p;
      };
      const bool centred = c == x[i];
      std::optional<Candidate> previous;  // the best so far, when it is not the centre
      if (!centred && best) previous = std::move(best);
      Candidate mid = centred && best ? std::move(*best) : at(with(c));
      Candidate minus = at(with(c - h)), plus = at(with(c + h));
      // The vertex of the parabola through the three plays, or (not concave)
      // a step of 2h towards the better side.
      double t = c;
      if (mid.ok && minus.ok && plus.ok) {
        const double curvature = (plus.value - 2.0 * mid.value + minus.value) / (h * h);
        const double slope = (plus.value - minus.value) / (2.0 * h);
        t = curvature < 0.0 ? c - slope / curvature : c + (slope >= 0.0 ? 2.0 * h : -2.0 * h);
      }
      t = std::clamp(t, lo, hi);
      const double before = x[i];
      std::optional<Candidate> round_best;
      std::vector<double> round_x = x;
      const auto consider = [&](Candidate&& cand, double where) {
        if (!round_best || (cand.ok && (!round_best->ok || cand.value > round_best->value))) {
          round_best = std::move(cand);
          round_x[i] = where;
        }
      };
      if (previous) consider(std::move(*previous), before);
      consider(std::move(mid), c);
      consider(std::move(minus), c - h);
      consider(std::move(plus), c + h);
      if (t != c && t != c - h && t != c + h) consider(at(with(t)), t);
      best = std::move(round_best);
      x = round_x;
      const double step = std::abs(x[i] - before);
      if (step > o.tolerance * width) moved = true;
      spacing[i] = std::clamp(4.0 * step, 1e-3 * width, spacing[i]);
    }
  }
  record["rounds"] = rounds;
  record["chosen"] = x;
  return best;
}

// response: plugin. The leader's decision, then the subgame's play after it.
// A decision that failed is returned in `failed` (the leader stays).
std::optional<Candidate> Own(const PlayerNode& leader, const State& state, Plays& plays,
                             Solver& solver, Json& record, std::optional<Response>& failed) {
  const auto* own = dynamic_cast<const SubgameDecision*>(leader.player.get());
  if (!own)  // composition checks this; a direct caller may not
    throw Error("stackelberg: player '" + leader.name +
                "' computes no decision of its own (gig::SubgameDecision)");
  Response d = own->Decide(*leader.follower_game, state, solver);
  record["exact"] = own->Exact();
  if (!d.details.is_null()) record["plugin"] = d.details;
  if (!IsUsable(d.solve.status)) {
    failed = std::move(d);
    return std::nullopt;
  }
  record["claimed_value"] = d.value;
  return plays.Play(d.move);
}

}  // namespace

const char* ToString(Selection selection) {
  switch (selection) {
    case Selection::kPessimistic: return "pessimistic";
    case Selection::kOptimistic: return "optimistic";
    case Selection::kDynamics: break;
  }
  return "dynamics";
}

Response LeadGame(const PlayerNode& leader, const State& state, const LeadOptions& options,
                  Solver* solver) {
  const auto start = std::chrono::steady_clock::now();
  if (!leader.follower_game || !leader.certifiable || (options.own && !solver) ||
      (!options.own && (options.local ? !leader.continuous_decisions : !leader.finite_decisions)))
    throw Error("stackelberg: player '" + leader.name +
                "' cannot lead its game (composition checks this; a direct caller may not)");
  if (options.selection != Selection::kDynamics && !leader.follower_game->perturbation)
    throw Error("stackelberg: selection: " + std::string(ToString(options.selection)) +
                " needs the game's perturbation of states (composition checks this)");
  Plays plays(leader, state, options);
  Json record{{"response", options.own ? "plugin" : options.local ? "local" : "enumerate"},
              {"selection", ToString(options.selection)}};
  std::optional<Response> failed;  // response: plugin: the leader's decision failed
  std::optional<Candidate> best = options.own     ? Own(leader, state, plays, *solver, record, failed)
                                  : options.local ? Search(leader, state, plays, options, record)
                                                  : Enumerate(leader, state, plays, options.tolerance, record);
  record["plays"] = plays.count();
  Response r;
  r.solve.iterations = plays.count();
  r.solve.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (failed) {
    r.solve.status = failed->solve.status;
    r.solve.solver_code = failed->solve.solver_code;
    r.solve.solver_message = "the leader's own decision failed: the leader stays (" +
                             failed->solve.solver_message + ")";
    r.solve.iterations += failed->solve.iterations;
    r.details["subgame"] = std::move(record);
    return r;
  }
  if (!best || !best->ok) {
    r.solve.status = SolveStatus::kFailed;
    r.solve.solver_message = "every one of the " + std::to_string(plays.count()) +
                             " plays of the subgame at " + leader.follower_game->path +
                             " had solver failures: the leader stays";
    if (best) record["equilibrium"] = best->play.record;
    r.details["subgame"] = std::move(record);
    return r;
  }
  r.solve.status = SolveStatus::kOptimal;
  r.value = best->value;
  record["value"] = best->value;
  if (best->decision) record["decision"] = best->decision->ToJson();
  if (!best->starts.is_null()) record["starts"] = best->starts;
  record["equilibrium"] = best->play.record;
  std::vector<std::shared_ptr<const Move>> moves;
  if (best->decision) moves.push_back(best->decision);
  for (auto& m : best->play.moves) moves.push_back(std::move(m));
  r.move = std::make_shared<SequenceMove>(std::move(moves));
  r.details["subgame"] = std::move(record);
  return r;
}

}  // namespace gig::concepts
