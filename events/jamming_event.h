// A realised jamming attack (plugin "jamming"): at step `start`, before the
// players' updates, the attacker's best response to the network as it is then
// (e.g. {plugin: jamming-exact, budget: 1}) is cut; the links stay cut for
// `duration` steps (absent: for good) and come back at the next step.
#pragma once

#include "gig/attacker.h"
#include "gig/event.h"
#include "gig/mas/mas_game.h"

namespace gig::mas {

class JammingEvent : public Event {
 public:
  JammingEvent(std::shared_ptr<const Game> game, std::shared_ptr<Attacker> attacker,
               EventWindow window);
  void Apply(int step, EventPhase phase, State& state) override;
  Json Targets() const override;

  static Schema ParamSchema();
  static std::unique_ptr<PluginObject> Create(const CreateContext& ctx);

 private:
  std::shared_ptr<const Game> game_;
  const MasGame& mas_;
  std::shared_ptr<Attacker> attacker_;
  EventWindow window_;
  std::vector<int> cut_;  // the links it cut
};

}  // namespace gig::mas
