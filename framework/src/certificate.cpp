#include "gig/certificate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <cstdio>
#include <functional>
#include <optional>

#include "gig/action_rules.h"
#include "gig/game_node.h"
#include "gig/stopping.h"

namespace gig {

namespace {

double Slack(double tolerance, double value) { return tolerance * std::max(1.0, std::abs(value)); }

// The follower's reply to `state`, checked: its value against the value
// rule it declared, when the game computes that rule (a reply whose value the
// rule contradicts is never certified, and counts at the rule's value; a
// follower's own rule is never recomputed); then, for a zero-sum follower
// whose action set is small, every action is evaluated (enumeration
// certifies the reply, and replaces it if the follower's own search missed a
// better action); otherwise the follower's declaration (exact or heuristic)
// stands.
struct CheckedReply {
  FollowerResponse reply;
  Json record = Json::object();
  bool exact = true;  // the reply is certified a best response
  std::string why;    // when not
};

std::string SixDigits(double v);

CheckedReply Reply(const Game& game, const FollowerNode& follower, const State& state,
                   const CertificateOptions& o) {
  CheckedReply c;
  c.reply = follower.follower->BestResponse(state);
  c.record["value"] = c.reply.value;
  c.record["action"] = c.reply.action ? RecordedAction(game, c.reply.action.get()) : Json(nullptr);
  const ActionDeclaration& declared = follower.properties.action;
  if (const auto ruled = DeclaredRuleValue(game, declared, state, c.reply.action.get());
      ruled && !(std::abs(c.reply.value - *ruled) <= Slack(o.tolerance, *ruled))) {
    c.record["value"] = *ruled;
    c.record["value_reported"] = c.reply.value;
    c.record["value_rule"] = declared.value_rule;
    c.record["exact"] = follower.properties.exact;
    c.record["enumerated"] = false;
    c.exact = false;
    c.why = "the follower reports " + SixDigits(c.reply.value) + " for its reply, but the rule it declares (" +
            declared.value_rule + ") gives " + SixDigits(*ruled) + " for that action";
    c.reply.value = *ruled;
    return c;
  }
  c.record["exact"] = follower.properties.exact;
  c.record["enumerated"] = false;
  if (!c.reply.details.is_null()) c.record["details"] = c.reply.details;
  c.exact = follower.properties.exact;
  if (!c.exact) c.why = "the follower's reply is a heuristic's (declared not exact) and was not enumerated";
  const bool can_enumerate = follower.action_set && follower.evaluation &&
                             follower.properties.minimises_leader_value && o.enumerate_up_to > 0;
  if (!can_enumerate) return c;
  const auto actions = follower.action_set->Actions(state);
  c.record["actions"] = actions.size();
  if (static_cast<long>(actions.size()) > o.enumerate_up_to) return c;
  double least = std::numeric_limits<double>::infinity();
  std::shared_ptr<const Action> argmin;
  for (const auto& a : actions) {
    ThrowIfStopRequested();
    const double v = follower.evaluation->ValueAfter(state, *a);
    if (v < least) least = v, argmin = a;
  }
  c.record["enumerated"] = true;
  c.exact = true;
  c.why.clear();
  if (!argmin) return c;  // no action: the reply (doing nothing) stands
  // How much better for the leader the follower's reply is than the best
  // action enumerated (0 for an exact follower, to rounding).
  c.record["gap"] = c.reply.value - least;
  if (c.reply.value - least > Slack(o.tolerance, least)) {
    c.record["replaced_by_enumeration"] = true;
    c.reply.action = argmin;
    c.reply.value = least;
    c.reply.details = Json();
  }
  return c;
}

// The player's value in `state` against its follower's checked reply.
struct Valued {
  double value = 0.0;
  Json follower;  // null: no follower
  bool exact = true;
  std::string why;
};

Valued ValueOf(const Game& game, const PlayerNode& node, const State& state,
               const CertificateOptions& o) {
  Valued v;
  if (!node.follower) {
    v.value = node.certifiable->ValueAt(state, nullptr);
    return v;
  }
  CheckedReply c = Reply(game, *node.follower, state, o);
  v.value = node.certifiable->ValueAt(state, &c.reply);
  v.follower = c.record;
  v.exact = c.exact;
  v.why = c.why;
  return v;
}

// The actions a closed-form best response anticipates: none, or the
// follower's reaction; nullopt when the subgame anticipates an action set
// (its working set is the subgame's to grow).
std::optional<std::vector<std::shared_ptr<const Action>>> ClosedFormAnticipation(
    const PlayerNode& node, const State& state) {
  if (!node.follower) return std::vector<std::shared_ptr<const Action>>{};
  if (node.follower->reaction && node.subgame && node.subgame->Uses() == Anticipation::kReaction)
    return std::vector<std::shared_ptr<const Action>>{node.follower->reaction->Reaction(state)};
  return std::nullopt;
}

// A leader of a game (PlayerNode::follower_game): its best decision against
// staying, each valued where the game's play from the state ends; exact when
// its decisions are enumerated.
Json CertifyLeader(PlayerNode& node, const State& state, Solver& solver,
                   const CertificateOptions& o) {
  Json j{{"name", node.name}};
  const Response r = node.subgame->Respond(node, state, solver);
  const Json subgame = r.details.value("subgame", Json::object());
  const std::string response = subgame.value("response", "");
  // The leader's own decision (response: plugin) when it declares it exact,
  // e.g. a finite leader's multiple LPs.
  const bool own_exact = response == "plugin" && subgame.value("exact", false);
  const bool enumerated = (node.finite_decisions != nullptr && response == "enumerate") || own_exact;
  j["method"] = own_exact ? "the leader's own exact decision"
                : enumerated ? "enumerated decisions"
                : response == "plugin" ? "the leader's own decision"
                : "local search";
  j["response"] = Json{{"status", ToString(r.solve.status)},
                       {"value", r.value},
                       {"plays", r.solve.iterations},
                       {"seconds", r.solve.seconds}};
  const SubgamePlay stay = PlaySubgame(*node.follower_game, state);
  std::vector<std::string> why;
  if (stay.outcome.solver_failures > 0)
    why.push_back("the game's play from the state had " + std::to_string(stay.outcome.solver_failures) +
                  " solver failures");
  const double now = node.certifiable->ValueAt(*stay.state, nullptr);
  j["value_now"] = now;
  j["true_value_now"] = now;
  if (!IsUsable(r.solve.status)) {
    why.push_back("the best response failed: " + std::string(ToString(r.solve.status)) + " (" +
                  r.solve.solver_message + ")");
  } else {
    const double gain = r.value - now;
    const double scale = std::max(std::abs(now), std::abs(r.value));
    j["value_best"] = r.value;
    j["true_value_best"] = r.value;
    j["epsilon"] = gain;
    j["epsilon_upper"] = gain;
    j["true_gain"] = gain;
    j["gain_bound"] = gain;
    j["relative_gain"] = gain <= Slack(o.tolerance, scale) || scale == 0 ? 0.0 : gain / scale;
    if (!enumerated)
      why.push_back(response == "plugin"
                        ? "its own decision (response: plugin) is not declared exact"
                        : "its decision was searched locally (response: local), not enumerated");
    const std::string selection = r.details.value("subgame", Json::object()).value("selection", "dynamics");
    if (selection != "dynamics")
      why.push_back("selection: " + selection + " values each decision over equilibria from perturbed "
                    "starts, and staying is valued at the dynamics' own equilibrium only");
  }
  j["certified"] = why.empty();
  if (!why.empty()) {
    std::string reason;
    for (const auto& w : why) reason += (reason.empty() ? "" : "; ") + w;
    j["reason"] = reason;
  }
  return j;
}

Json CertifyPlayer(const Game& game, PlayerNode& node, const State& state, Solver& solver,
                   const CertificateOptions& o) {
  Json j = Json::object();
  j["name"] = node.name;
  if (node.follower_game && node.certifiable) return CertifyLeader(node, state, solver, o);
  if (!node.certifiable) {
    j["certified"] = false;
    j["reason"] = "the player offers no value for the certificate (gig::CertifiableValue)";
    return j;
  }
  // The best response from scratch: in closed form when the player has one,
  // else through its subgame (a fresh concept, so no warm start).
  std::optional<Response> r;
  if (const auto anticipated = ClosedFormAnticipation(node, state))
    r = node.certifiable->ClosedFormResponse(state, *anticipated);
  j["method"] = r ? "closed form" : "solved";
  if (!r) r = node.subgame->Respond(node, state, solver);
  Json response{{"status", ToString(r->solve.status)},
                {"value", r->value},
                {"iterations", r->solve.iterations},
                {"seconds", r->solve.seconds},
                {"move", r->move ? r->move->ToJson() : Json::object()}};
  if (!r->solve.solver_message.empty()) response["solver_message"] = r->solve.solver_message;
  if (r->details.contains("anticipated_actions"))
    response["working_set"] = r->details["anticipated_actions"];
  if (r->details.contains("scenario_rounds")) response["rounds"] = r->details["scenario_rounds"];
  j["response"] = response;

  std::vector<std::string> why;
  // Staying, under the player's own formulation and in truth.
  Response stay;
  stay.move = ScaledOrStay(r->move, 0.0);
  const Valued own_now =
      ValueOf(game, node, *AnticipatedStateOf(node.anticipation_model, state, stay), o);
  const Valued true_now = ValueOf(game, node, state, o);
  j["value_now"] = own_now.value;
  j["true_value_now"] = true_now.value;
  if (!own_now.exact) why.push_back("now: " + own_now.why);

  if (!IsUsable(r->solve.status)) {
    why.push_back("the best response's solve failed: " + std::string(ToString(r->solve.status)) +
                  (r->solve.solver_message.empty() ? "" : " (" + r->solve.solver_message + ")"));
  } else if (!r->robust) {
    why.push_back("the best response is not a robust response (e.g. a recovery move)");
  } else {
    const std::unique_ptr<State> anticipated = AnticipatedStateOf(node.anticipation_model, state, *r);
    std::unique_ptr<State> after = state.Clone();
    if (r->move) r->move->ApplyTo(*after);
    const Valued own_best = ValueOf(game, node, *anticipated, o);
    const Valued true_best = ValueOf(game, node, *after, o);
    j["value_best"] = own_best.value;
    j["true_value_best"] = true_best.value;
    j["epsilon"] = own_best.value - own_now.value;
    // The program's optimum bounds the best deviation's value from above
    // (its working set is a subset of the follower's actions).
    j["epsilon_upper"] = r->value - own_now.value;
    j["true_gain"] = true_best.value - true_now.value;
    if (!own_best.exact) why.push_back("at the deviation: " + own_best.why);
    const double open = r->value - own_best.value;
    j["working_set_gap"] = open;
    // The most any move it may make gains: the program's optimum bounds every
    // deviation; relative to the values' magnitude, so that the verdict does
    // not depend on the payoffs' unit. A gain within the certificate's
    // resolution (the tolerance) is none: at a value near 0 rounding alone
    // would be a large share of it.
    const double gain = std::max(own_best.value, r->value) - own_now.value;
    const double scale = std::max({std::abs(own_now.value), std::abs(own_best.value), std::abs(r->value)});
    j["gain_bound"] = gain;
    j["relative_gain"] = gain <= Slack(o.tolerance, scale) || scale == 0 ? 0.0 : gain / scale;
    if (open > Slack(o.tolerance, r->value))
      why.push_back("the working set is not closed: the program's value exceeds the deviation's "
                    "robust value by " + std::to_string(open));
    // Its working set is of the follower's actions, so the program's optimum
    // can only exceed the follower's reply: far below it (beyond the
    // verdict's threshold), the program values the follower's actions
    // otherwise than the follower does (e.g. a lost robot as an isolated
    // vertex), and it bounds nothing.
    if (node.follower && -open > std::max(Slack(o.tolerance, own_best.value),
                                          o.epsilon * std::abs(own_best.value)))
      why.push_back("the best response's program values the follower's reply at " + SixDigits(r->value) +
                    ", the follower at " + SixDigits(own_best.value) +
                    ": the program does not anticipate the follower's actions as the follower values "
                    "them (its declared value rule)");
    if (node.follower) {
      j["follower"] = own_best.follower;
      j["follower"]["now"] = own_now.follower;
      j["follower"]["true_now"] = true_now.follower;
      j["follower"]["true_best"] = true_best.follower;
    }
  }
  j["certified"] = why.empty();
  if (!why.empty()) {
    std::string reason;
    for (const auto& w : why) reason += (reason.empty() ? "" : "; ") + w;
    j["reason"] = reason;
  }
  return j;
}

std::string SixDigits(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

// "by a move of at most 0.2" when the player's config bounds its move.
std::string MoveBound(const Json& config, const std::string& player) {
  const Json players = config.is_object() && config.contains("game") && config["game"].is_object()
                           ? config["game"].value("players", Json::array())
                           : Json::array();
  for (const auto& p : players)
    if (p.is_object() && p.value("name", Json()) == player && p.contains("max_move") && p["max_move"].is_number())
      return "by a move of at most " + SixDigits(p["max_move"].get<double>());
  return "by deviating";
}

std::string Percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g %%", 100 * fraction);
  return text;
}

}  // namespace

Json Certify(Composition& composition, const State& state, const CertificateOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Json players = Json::array();
  double epsilon = -std::numeric_limits<double>::infinity();
  double true_epsilon = epsilon, relative = epsilon;
  double nash_conv = 0.0;
  bool computed_any = false, all_exact = true, approximate = false;
  std::string inexact, above;
  // Every player of the tree, each within its own node (with its node's
  // solver); players inside nested games are named by their node's path.
  struct Entry {
    PlayerNode* node;
    Solver* solver;
    std::string path;  // "" at the top
  };
  std::vector<Entry> entries;
  std::function<void(std::vector<PlayerNode>&, Solver&, const std::string&)> walk =
      [&](std::vector<PlayerNode>& nodes, Solver& solver, const std::string& path) {
        for (PlayerNode& n : nodes) {
          if (!n.as_game) entries.push_back({&n, n.solver ? n.solver.get() : &solver, path});
          for (GameNode* g : {n.as_game.get(), n.follower_game.get()})
            if (g) walk(g->players, *g->solver, g->path);
        }
      };
  walk(composition.players, *composition.solver, "");
  for (const Entry& entry : entries) {
    PlayerNode& node = *entry.node;
    ThrowIfStopRequested();
    Json p = CertifyPlayer(*composition.game, node, state, *entry.solver, options);
    if (!entry.path.empty()) p["node"] = entry.path;
    approximate = approximate || node.anticipation_model != nullptr;
    if (p.contains("epsilon")) {
      computed_any = true;
      epsilon = std::max(epsilon, p["epsilon"].get<double>());
      true_epsilon = std::max(true_epsilon, p["true_gain"].get<double>());
      nash_conv += p["epsilon"].get<double>();
      const double rel = p["relative_gain"].get<double>();
      relative = std::max(relative, rel);
      p["within_threshold"] = rel <= options.epsilon;
      if (rel > options.epsilon)
        above += (above.empty() ? "" : "; ") + node.name + " gains up to " + SixDigits(p["gain_bound"].get<double>()) +
                 " (" + Percent(rel) + " of its value " + SixDigits(p["value_now"].get<double>()) + ") " +
                 MoveBound(composition.config, node.name);
    }
    if (!p["certified"].get<bool>()) {
      all_exact = false;
      inexact += (inexact.empty() ? "" : "; ") + node.name + ": " + p["reason"].get<std::string>();
    }
    players.push_back(std::move(p));
  }
  const bool exact = all_exact && computed_any;
  const bool within = computed_any && relative <= options.epsilon;
  Json c = Json::object();
  c["epsilon"] = computed_any ? Json(epsilon) : Json(nullptr);
  c["nash_conv"] = computed_any ? Json(nash_conv) : Json(nullptr);
  c["true_epsilon"] = computed_any ? Json(true_epsilon) : Json(nullptr);
  c["relative_epsilon"] = computed_any ? Json(relative) : Json(nullptr);
  c["epsilon_threshold"] = options.epsilon;
  c["exact"] = exact;
  c["certified"] = exact && within;
  c["tolerance"] = options.tolerance;
  const std::string game = approximate ? "the linearised game" : "the game";
  std::string verdict;
  if (!exact) {
    verdict = "not certified: " + inexact;
    if (computed_any)
      verdict += "; the gains as computed give ε = " + SixDigits(epsilon) + ", not certified";
  } else if (!within) {
    verdict = "not an equilibrium: " + above + "; more than the threshold " + SixDigits(options.epsilon) +
              " (--epsilon) of its value";
  } else {
    verdict = "an ε-meta-equilibrium of " + game + " with ε = " + SixDigits(epsilon) + " (at most " +
              Percent(std::max(relative, 0.0)) + " of a player's value; threshold " + SixDigits(options.epsilon) + ")";
    if (epsilon <= options.tolerance) verdict += " (a meta-equilibrium to tolerance)";
    if (approximate)
      verdict += "; with exact weights these deviations gain at most " + SixDigits(true_epsilon);
  }
  c["verdict"] = verdict;
  c["players"] = players;
  c["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return c;
}

}  // namespace gig
