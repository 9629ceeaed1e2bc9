#include "jamming_event.h"

#include "gig/error.h"
#include "gig/slot.h"

namespace gig::mas {

JammingEvent::JammingEvent(std::shared_ptr<const Game> game, std::shared_ptr<Attacker> attacker,
                           EventWindow window)
    : game_(std::move(game)),
      mas_(AsMasGame(game_, "jamming")),
      attacker_(std::move(attacker)),
      window_(window) {}

void JammingEvent::Apply(int step, EventPhase phase, State& state) {
  if (phase != EventPhase::kBeforeUpdates) return;
  MasState& s = AsMas(state);
  if (step == window_.start) {
    const AttackResponse best = attacker_->BestResponse(state);
    auto* cut = dynamic_cast<const LinkCut*>(best.action.get());
    if (!cut) throw Error("jamming: the attacker's best response is not a set of links to cut");
    cut_ = cut->links();
    s.jammed().insert(cut_.begin(), cut_.end());
  }
  if (window_.end >= 0 && step == window_.end + 1)
    for (int k : cut_) s.jammed().erase(k);
}

Json JammingEvent::Targets() const {
  Json links = Json::array();
  for (int k : cut_) links.push_back(mas_.LinkName(k));
  return Json{{"links", links}};
}

Schema JammingEvent::ParamSchema() {
  Schema s;
  s.Slot("attacker", kind::kFollower,
         "whose best response is cut: {plugin: jamming-exact, budget: 1, ...}")
      .Required();
  return s;
}

std::unique_ptr<PluginObject> JammingEvent::Create(const CreateContext& ctx) {
  AsMasGame(ctx.game, "jamming");
  if (!ctx.registry) throw PluginError("jamming needs the registry to create its attacker");
  const Params& p = ctx.params;
  SlotSection slot = ValidateSlot(*ctx.registry, kind::kFollower, p.Raw("attacker"),
                                  JoinPath(p.path(), "attacker"), p.source());
  auto follower = CreateFromSlot<Follower>(*ctx.registry, kind::kFollower, slot, ctx.game);
  auto attacker = std::dynamic_pointer_cast<Attacker>(follower);
  if (!attacker || !follower->Properties().minimises_leader_value)
    throw p.Error("attacker", "'" + slot.spec->name +
                                  "' is a follower but not an attacker (one that minimises its "
                                  "leader's value and cuts links); name an attacker, e.g. "
                                  "jamming-exact");
  return std::make_unique<JammingEvent>(ctx.game, attacker, WindowOf(p));
}

}  // namespace gig::mas
