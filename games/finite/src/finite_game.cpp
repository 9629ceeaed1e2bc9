#include "gig/finite/finite_game.h"

#include <algorithm>
#include <cmath>
#include <string_view>

#include "gig/finite/memory_plan.h"
#include "gig/fnv1a.h"
#include "gig/text.h"

namespace gig::finite {

int NamedGame::PlayerIndex(const std::string& name) const {
  const auto it = std::find(players.begin(), players.end(), name);
  return it == players.end() ? -1 : static_cast<int>(it - players.begin());
}

std::string NamedGame::PlayerList() const {
  std::string list;
  for (const std::string& p : players) list += (list.empty() ? "" : ", ") + p;
  return list;
}

double FiniteState::DistanceTo(const State& other) const {
  const MixedProfile& theirs = AsFinite(other, "finite").profile();
  double d = 0.0;
  for (std::size_t p = 0; p < profile_.size(); ++p)
    d = std::max(d, (profile_[p] - theirs.at(p)).lpNorm<Eigen::Infinity>());
  return d;
}

const FiniteState& AsFinite(const State& state, const char* who) {
  const auto* s = dynamic_cast<const FiniteState*>(&state);
  if (s == nullptr) throw Error(std::string(who) + ": given a state of another game");
  return *s;
}

void StrategyMove::ApplyTo(State& state) const {
  auto* s = dynamic_cast<FiniteState*>(&state);
  if (s == nullptr) throw Error("finite: a strategy move applied to a state of another game");
  s->SetStrategy(player_, to_);
}

Json StrategyMove::ToJson() const {
  return Json{{"player", name_}, {"strategy", StrategyJson(actions_, to_)}};
}

std::shared_ptr<const Move> StrategyMove::Scaled(double factor) const {
  return std::make_shared<StrategyMove>(player_, name_, actions_, from_,
                                        from_ + factor * (to_ - from_));
}

Json StrategyJson(const std::vector<std::string>& actions, const Eigen::VectorXd& strategy) {
  Json j = Json::object();
  // Reserved: an ordered object grows as a vector whose pairs have a const
  // key, so each growth copies every entry so far.
  j.get_ref<Json::object_t&>().reserve(actions.size());
  for (std::size_t a = 0; a < actions.size(); ++a) j[actions[a]] = strategy[a];
  return j;
}

std::unique_ptr<State> FiniteGame::InitialState() const {
  std::lock_guard<std::mutex> lock(notes_mutex_);
  for (const Note& f : followers_)
    for (const Note& c : controllers_) {
      if (f.section.rfind(c.section + ".", 0) != 0) continue;  // c anticipates f
      if (c.player == f.player)
        throw ConfigError(f.at->path(),
                          "player '" + named_.players[f.player] +
                              "' cannot be its own follower: a leader anticipates another "
                              "player of the game",
                          f.at->line(), f.at->file());
      if (c.player != f.leader)
        throw ConfigError(f.at_leader->path(),
                          "the follower of '" + named_.players[f.leader] +
                              "' is anticipated by the player controlling '" +
                              named_.players[c.player] + "': a follower replies to its own leader",
                          f.at_leader->line(), f.at_leader->file());
    }
  return std::make_unique<FiniteState>(named_.start);
}

void FiniteGame::NoteController(int player, const std::string& section) const {
  std::lock_guard<std::mutex> lock(notes_mutex_);
  controllers_.push_back({player, section, std::nullopt, -1, std::nullopt});
}

void FiniteGame::NoteFollower(int player, int leader, const Params& where,
                              const std::string& key) const {
  std::lock_guard<std::mutex> lock(notes_mutex_);
  followers_.push_back({player, where.path(), where.Error(key, ""), leader, where.Error("leader", "")});
}

Json FiniteGame::Describe(const State& state) const {
  const MixedProfile& profile = AsFinite(state, "finite").profile();
  const std::vector<double> payoffs = ExpectedPayoffs(named_.game, profile);
  Json strategies = Json::object(), expected = Json::object();
  for (std::size_t p = 0; p < named_.players.size(); ++p) {
    strategies[named_.players[p]] = StrategyJson(named_.actions[p], profile[p]);
    expected[named_.players[p]] = payoffs[p];
  }
  return Json{{"nash_conv", NashConv(named_.game, profile)},
              {"profile", strategies},
              {"payoffs", expected}};
}

Json FiniteGame::DescribeModel() const {
  Json players = Json::array();
  for (std::size_t p = 0; p < named_.players.size(); ++p)
    players.push_back(Json{{"name", named_.players[p]}, {"actions", named_.actions[p]}});
  const std::size_t entries = named_.players.size() * named_.game.num_profiles();
  if (entries > kMaxRecordedPayoffs) {
    // A table of millions of payoffs would make run.json hundreds of MB (and
    // its JSON several times that in memory); the config rebuilds it.
    Json digests = Json::object();
    for (std::size_t p = 0; p < named_.players.size(); ++p) {
      const std::vector<double>& t = named_.game.payoff_table(static_cast<int>(p));
      digests[named_.players[p]] = Fnv1a64Hex(
          std::string_view(reinterpret_cast<const char*>(t.data()), t.size() * sizeof(double)));
    }
    return Json{{"players", players},
                {"payoff_tables",
                 {{"entries", entries}, {"fnv1a64", digests}, {"source", "config." + named_.source}}}};
  }
  Json payoffs = Json::object();
  for (std::size_t p = 0; p < named_.players.size(); ++p)
    payoffs[named_.players[p]] = named_.game.payoff_table(static_cast<int>(p));
  // Tables flat, player 0's action most significant (docs/finite.md).
  return Json{{"players", players}, {"payoffs", payoffs}};
}

std::vector<std::pair<std::string, double>> FiniteGame::Columns(const State& state) const {
  const MixedProfile& profile = AsFinite(state, "finite").profile();
  std::vector<std::pair<std::string, double>> columns;
  for (std::size_t p = 0; p < named_.players.size(); ++p)
    for (std::size_t a = 0; a < named_.actions[p].size(); ++a)
      columns.emplace_back(named_.players[p] + "." + named_.actions[p][a], profile[p][a]);
  return columns;
}

double FiniteGame::Value(const State& state) const {
  const double value = NashConv(named_.game, AsFinite(state, "finite").profile());
  // Bounded payoffs (normal_form.h) keep it finite; a run never converges on an infinite one.
  if (!std::isfinite(value)) throw Error("finite: NashConv is not a finite number");
  return value;
}

std::vector<std::string> FiniteGame::UncontrolledNotes(
    const std::vector<std::string>& controlled) const {
  std::vector<std::string> notes;
  for (const std::string& p : named_.players)
    if (std::find(controlled.begin(), controlled.end(), p) == controlled.end())
      notes.push_back("player " + p + " of the game: no player controls it; its mixed strategy "
                      "stays as it starts");
  return notes;
}

const FiniteGame& RequireFinite(const CreateContext& ctx, const char* plugin) {
  const auto* g = dynamic_cast<const FiniteGame*>(ctx.game.get());
  if (g == nullptr)
    throw ConfigError(ctx.params.path(),
                      std::string(plugin) + " plays the finite game (model: {game: finite})",
                      LineOf(ctx.params.node()), ctx.params.source().file);
  return *g;
}

}  // namespace gig::finite
