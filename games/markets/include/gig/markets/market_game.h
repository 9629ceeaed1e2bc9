// The market game (plugin "market"): the model of gig/markets/market.h read
// from the document's `model` section:
//
//   model: {game: market, a: 10, b: 1,
//           firms: [{name: L, cost: 1}, {name: F, cost: 2, quantity: 0}]}
//
// Every firm must be able to sell at a positive margin (cost < a), or it has
// no positive output whatever the others do. The firms' players and the
// followers anticipated by leaders note themselves with the game when they are
// made; InitialState then checks the composition as a whole (each firm has at
// most one player; each anticipated follower is a firm some player controls,
// so that the reaction a leader anticipates is actually played; no firm is its
// own follower; at most one regulator) and throws ConfigError naming the key
// path and line if not. With a regulator (market-regulator) the state's tax
// starts where the regulator says and every recorded step also says the tax
// and the welfare; without one the tax is 0 and is not recorded.
#pragma once

#include <atomic>
#include <mutex>
#include <string>
#include <vector>

#include "gig/game.h"
#include "gig/markets/market.h"
#include "gig/params.h"
#include "gig/state_perturbation.h"
#include "gig/plugin.h"

namespace gig::markets {

class MarketGame : public Game, public StateFromRecord, public StatePerturbation {
 public:
  explicit MarketGame(MarketModel model) : model_(std::move(model)) {}
  const MarketModel& model() const { return model_; }

  std::unique_ptr<State> InitialState() const override;
  Json Describe(const State& state) const override;
  Json DescribeModel() const override;
  std::vector<std::pair<std::string, double>> Columns(const State& state) const override;
  std::string ValueName() const override { return "price"; }
  // The firms' programs are NLPs (solver family: nonlinear).
  GameProperties Properties() const override { return {ProgramClass::kNonlinear}; }
  GameLanguage Language() const override {
    return {"P", "market price", "reaction", "price after the follower's reaction", "firm"};
  }
  double Value(const State& state) const override;
  // The quantities of a recorded step (Describe's "quantities").
  std::unique_ptr<State> RestoreState(const Json& record, const std::string& path) const override;
  // The quantities of the firms among `parts` (names), each moved by at most
  // `scale` and kept ≥ 0 (market_perturbation.cpp).
  std::unique_ptr<State> PerturbedState(const State& state, const std::vector<std::string>& parts,
                                        std::uint64_t seed, double scale) const override;

  // Where in the document a firm's player or an anticipated follower was made
  // (`where` is the plugin's section; `key` the key naming the firm).
  void NoteController(int firm, const Params& where, const std::string& key) const;
  void NoteFollower(int firm, const Params& where, const std::string& key) const;
  // A regulator sets the tax within [min, max], starting at `start`.
  void NoteRegulator(double min, double max, double start, const Params& where) const;
  bool Taxed() const { return taxed_; }

 private:
  struct Note {
    int firm;
    ConfigError at;  // the error to throw if this note is wrong
    std::string section;
  };
  MarketModel model_;
  mutable std::mutex notes_mutex_;
  mutable std::vector<Note> controllers_;
  mutable std::vector<Note> followers_;
  struct RegulatorNote {
    double min, max, start;
    ConfigError at;
    std::string section;
  };
  mutable std::vector<RegulatorNote> regulators_;
  mutable std::atomic<bool> taxed_{false};
};

Schema MarketGameSchema();
std::unique_ptr<PluginObject> CreateMarketGame(const CreateContext& ctx);

// The market game a plugin was made for; throws ConfigError at `where` if the
// model is of another game family.
const MarketGame& RequireMarket(const CreateContext& ctx);

}  // namespace gig::markets
