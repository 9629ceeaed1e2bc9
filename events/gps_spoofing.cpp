#include "gps_spoofing.h"

#include "gig/error.h"

namespace gig::mas {

GpsSpoofing::GpsSpoofing(std::shared_ptr<const Game> game, const Params& params)
    : game_(std::move(game)),
      mas_(AsMasGame(game_, "gps-spoofing")),
      window_(WindowOf(params)),
      choice_(mas_, params),
      offset_(params.Child("offset")),
      restore_(params.GetString("recover") == "restore") {}

void GpsSpoofing::Apply(int step, EventPhase phase, State& state) {
  if (phase != EventPhase::kBeforeUpdates) return;
  MasState& s = AsMas(state);
  if (step == window_.start) {
    robot_ = choice_.Choose(mas_.model(), s);
    if (robot_ < 0) throw Error("gps-spoofing: no robot left to spoof at step " + std::to_string(step));
    before_ = s.positions().row(robot_);
    s.pinned().insert(robot_);
  }
  if (robot_ < 0) return;
  if (window_.Active(step)) s.positions().row(robot_) += offset_.Draw();
  if (window_.end >= 0 && step == window_.end + 1) {
    s.pinned().erase(robot_);
    if (restore_) s.positions().row(robot_) = before_;
  }
}

void GpsSpoofing::Preflight(State& state) const {
  choice_.CheckAvailable(mas_.model(), AsMas(state), window_.start);
}

Json GpsSpoofing::Targets() const {
  Json robots = Json::array();
  if (robot_ >= 0) robots.push_back(mas_.model().robot_ids()[robot_]);
  return Json{{"robots", robots}};
}

Schema GpsSpoofing::ParamSchema() {
  Schema s;
  RobotChoice::AddKeys(s);
  s.Object("offset", OffsetDistribution::ParamSchema(),
           "ε(k), the disruptive signal added to the position at each attacked step")
      .Required();
  s.Enum("recover", {"reboot", "restore"},
         "on detection: reboot (back under control where it is) or restore (back to its "
         "pre-attack position first)")
      .Default("reboot");
  return s;
}

std::unique_ptr<PluginObject> GpsSpoofing::Create(const CreateContext& ctx) {
  return std::make_unique<GpsSpoofing>(ctx.game, ctx.params);
}

}  // namespace gig::mas
