#include "robot_failure.h"

#include "gig/error.h"

namespace gig::mas {

RobotFailure::RobotFailure(std::shared_ptr<const Game> game, const Params& params)
    : game_(std::move(game)),
      mas_(AsMasGame(game_, "robot-failure")),
      window_(WindowOf(params)),
      choice_(mas_, params) {
  if (params.Has("duration"))
    throw params.Error("duration", "a lost robot does not come back: leave duration out");
}

void RobotFailure::Apply(int step, EventPhase phase, State& state) {
  if (phase != EventPhase::kBeforeUpdates || step != window_.start) return;
  MasState& s = AsMas(state);
  robot_ = choice_.Choose(mas_.model(), s);
  if (robot_ < 0) throw Error("robot-failure: no robot left to lose at step " + std::to_string(step));
  s.failed().insert(robot_);
  s.pinned().erase(robot_);
}

void RobotFailure::Preflight(State& state) const {
  MasState& s = AsMas(state);
  choice_.CheckAvailable(mas_.model(), s, window_.start);
  // A robot given by id is foreseeably lost: later events must not count on it.
  if (choice_.fixed()) s.failed().insert(choice_.robot());
}

Json RobotFailure::Targets() const {
  Json robots = Json::array();
  if (robot_ >= 0) robots.push_back(mas_.model().robot_ids()[robot_]);
  return Json{{"robots", robots}};
}

Schema RobotFailure::ParamSchema() {
  Schema s;
  RobotChoice::AddKeys(s);
  return s;
}

std::unique_ptr<PluginObject> RobotFailure::Create(const CreateContext& ctx) {
  return std::make_unique<RobotFailure>(ctx.game, ctx.params);
}

}  // namespace gig::mas
