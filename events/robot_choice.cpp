#include "robot_choice.h"

#include "gig/mas/network.h"

namespace gig::mas {

void RobotChoice::AddKeys(Schema& s) {
  s.String("robot", "the robot hit: its id (e.g. uav.1) or max-degree (largest weighted degree)")
      .Required()
      .AsName();
  s.String("layer", "with robot: max-degree, choose among this layer's robots only").AsName();
}

RobotChoice::RobotChoice(const MasGame& game, const Params& params) : params_(params) {
  const Model& model = game.model();
  const std::string robot = params.GetString("robot");
  if (robot == "max-degree") {
    if (params.Has("layer")) {
      const std::string name = params.GetString("layer");
      layer_ = model.FindLayer(name);
      if (layer_ < 0) {
        std::string known;
        for (const auto& l : model.layers()) known += (known.empty() ? "" : ", ") + l.name;
        throw params.Error("layer", "no layer named '" + name + "' (layers: " + known + ")");
      }
    }
    return;
  }
  robot_ = model.FindRobot(robot);
  if (robot_ < 0)
    throw params.Error("robot", "no robot '" + robot + "' (expected a robot id such as " +
                                    model.robot_ids()[0] + ", or max-degree)");
  if (params.Has("layer"))
    throw params.Error("layer", "layer applies to robot: max-degree only (the robot is " + robot +
                                    ")");
}

int RobotChoice::Choose(const Model& model, const MasState& state) const {
  if (robot_ >= 0) return state.failed().count(robot_) ? -1 : robot_;
  const NetworkOf net = StateNetwork(model, state);
  std::vector<double> degree(model.num_robots(), 0.0);
  for (size_t k = 0; k < model.links().size(); ++k) {
    degree[model.links()[k].i] += net.weights(static_cast<Eigen::Index>(k));
    degree[model.links()[k].j] += net.weights(static_cast<Eigen::Index>(k));
  }
  int best = -1;
  for (int r : net.alive) {
    if (layer_ >= 0 && model.layer_of(r) != layer_) continue;
    if (best < 0 || degree[r] > degree[best]) best = r;
  }
  return best;
}

void RobotChoice::CheckAvailable(const Model& model, const MasState& state, int step) const {
  if (Choose(model, state) >= 0) return;
  const std::string when = " at step " + std::to_string(step);
  if (robot_ >= 0)
    throw params_.Error("robot", "robot " + model.robot_ids()[robot_] +
                                     " is lost by an earlier event before" + when);
  if (layer_ >= 0)
    throw params_.Error("layer", "max-degree on an empty layer: no robot of layer '" +
                                     model.layers()[layer_].name +
                                     "' is left in the network" + when);
  throw params_.Error("robot", "max-degree: no robot is left in the network" + when);
}

}  // namespace gig::mas
