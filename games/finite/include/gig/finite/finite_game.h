// The finite game (plugin "finite"): a normal-form game whose state is one
// mixed strategy per player. Its value is the NashConv of that profile (the
// sum of the players' gains from deviating, 0 exactly at a Nash
// equilibrium); its moves set one player's mixed strategy. How the model is
// read from YAML is finite_model_reader.h.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "gig/error.h"
#include "gig/finite/mixed_profile.h"
#include "gig/finite/normal_form.h"
#include "gig/game.h"
#include "gig/params.h"
#include "gig/plugin.h"

namespace gig::finite {

// The game with the names a document gives its players and actions.
struct NamedGame {
  NormalFormGame game;
  std::vector<std::string> players;
  std::vector<std::vector<std::string>> actions;  // per player
  MixedProfile start;                             // the initial profile
  // The config key the tables come from, e.g. "model.generate" (run.json's
  // model names it when the tables are too large to record).
  std::string source = "model";

  int PlayerIndex(const std::string& name) const;  // −1: none
  std::string PlayerList() const;                  // "row, col"
};

class FiniteState : public State {
 public:
  explicit FiniteState(MixedProfile profile) : profile_(std::move(profile)) {}
  std::unique_ptr<State> Clone() const override { return std::make_unique<FiniteState>(*this); }
  double DistanceTo(const State& other) const override;
  const MixedProfile& profile() const { return profile_; }
  void SetStrategy(int player, const Eigen::VectorXd& strategy) { profile_.at(player) = strategy; }

 private:
  MixedProfile profile_;
};

const FiniteState& AsFinite(const State& state, const char* who);

// Sets one player's mixed strategy to `to`; seen from a state where it was
// `from`. Scaled(f): the convex step from + f (to − from).
class StrategyMove : public Move, public ScalableMove {
 public:
  StrategyMove(int player, std::string name, std::vector<std::string> actions,
               Eigen::VectorXd from, Eigen::VectorXd to)
      : player_(player), name_(std::move(name)), actions_(std::move(actions)),
        from_(std::move(from)), to_(std::move(to)) {}
  void ApplyTo(State& state) const override;
  double Size() const override { return (to_ - from_).lpNorm<Eigen::Infinity>(); }
  Json ToJson() const override;
  std::shared_ptr<const Move> Scaled(double factor) const override;

 private:
  int player_;
  std::string name_;
  std::vector<std::string> actions_;
  Eigen::VectorXd from_, to_;
};

// {action name: probability} of one player's strategy.
Json StrategyJson(const std::vector<std::string>& actions, const Eigen::VectorXd& strategy);

class FiniteGame : public Game, public ControlNotes, public StateFromRecord {
 public:
  explicit FiniteGame(NamedGame named) : named_(std::move(named)) {}
  const NamedGame& named() const { return named_; }
  const NormalFormGame& game() const { return named_.game; }

  // The commitment LPs are LPs: conic solvers (csdp by default).
  GameProperties Properties() const override { return {ProgramClass::kConic}; }
  GameLanguage Language() const override {
    // The assessed follower's value is its leader's payoff (finite_follower.h),
    // so its outcome says so rather than "NashConv after ...".
    return {"NashConv", "sum of the players' gains from deviating", "reply",
            "leader's expected payoff after the follower's reply", "player"};
  }
  std::unique_ptr<State> InitialState() const override;
  Json Describe(const State& state) const override;
  // The players, their actions and the payoff tables (flat, player 0's
  // action most significant); above kMaxRecordedPayoffs payoffs in all
  // (gig/finite/memory_plan.h), instead of the tables their digest and the
  // config key they come from (docs/finite.md).
  Json DescribeModel() const override;
  std::vector<std::pair<std::string, double>> Columns(const State& state) const override;
  std::string ValueName() const override { return "nash_conv"; }
  double Value(const State& state) const override;
  std::vector<std::string> UncontrolledNotes(
      const std::vector<std::string>& controlled) const override;
  // A recorded step's `profile` ({player: {action: probability}}, as
  // Describe writes it) as a state, for gig verify (finite_state_record.cpp);
  // ConfigError at <path>.profile... when a strategy is missing or not one.
  std::unique_ptr<State> RestoreState(const Json& record, const std::string& path) const override;

  // Where a follower of game player `player` (following `leader`) was made,
  // and where each player that controls a game player sits (`section`, e.g.
  // "game.players[0]"): InitialState refuses a player that follows itself and
  // a follower anticipated by another player than its leader.
  void NoteController(int player, const std::string& section) const;
  void NoteFollower(int player, int leader, const Params& where, const std::string& key) const;

 private:
  struct Note {
    int player;
    std::string section;
    std::optional<ConfigError> at;         // a follower's `player` key
    int leader = -1;                       // a follower's leader
    std::optional<ConfigError> at_leader;  // a follower's `leader` key
  };
  NamedGame named_;
  mutable std::mutex notes_mutex_;
  mutable std::vector<Note> controllers_, followers_;
};

// The finite game a plugin was made for; ConfigError at the plugin's section
// if the model is of another family.
const FiniteGame& RequireFinite(const CreateContext& ctx, const char* plugin);

}  // namespace gig::finite
