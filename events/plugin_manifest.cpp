// The realised-attack plugin library (events of the MAS connectivity game).
#include "gig/plugin.h"
#include "gps_spoofing.h"
#include "jamming_event.h"
#include "robot_failure.h"

namespace {

gig::Manifest BuildManifest() {
  gig::Manifest m;
  m.library = "gig-events";
  m.plugins.push_back(gig::PluginSpec{
      "jamming", gig::kind::kEvent, "1.0.0",
      "cuts the attacker's best response at a step, for a duration or for good",
      gig::mas::JammingEvent::ParamSchema(), gig::mas::JammingEvent::Create});
  m.plugins.push_back(gig::PluginSpec{
      "gps-spoofing", gig::kind::kEvent, "1.0.0",
      "forces a robot's position by seeded offsets for a duration; reboot or restore on detection",
      gig::mas::GpsSpoofing::ParamSchema(), gig::mas::GpsSpoofing::Create});
  m.plugins.push_back(gig::PluginSpec{
      "robot-failure", gig::kind::kEvent, "1.0.0",
      "a robot is lost at a step: its links vanish and the game goes on without it",
      gig::mas::RobotFailure::ParamSchema(), gig::mas::RobotFailure::Create});
  return m;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
