// Realised attacks and other disruptions that happen during a run ("events"):
// plugins of kind "event", listed under the document's top-level `events`:
//   events:
//     - {plugin: gps-spoofing, name: spoof, start: 9, duration: 6, ...}
// The framework owns `name`, `start` and `duration` (absent: for good); the
// dynamics calls Apply at every step, before and after the players' updates,
// and the plugin changes the state in its own game's terms.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "gig/game.h"
#include "gig/interface_version.h"
#include "gig/params.h"

namespace gig {

enum class EventPhase { kBeforeUpdates, kAfterUpdates };

// The steps an event is active: start … end (end −1: to the end of the run).
struct EventWindow {
  int start = 1;
  int end = -1;
  bool Active(int step) const { return step >= start && (end < 0 || step <= end); }
  // Whether the event still has something to do after `step` (it starts
  // later, or it ends and is undone at end + 1).
  bool PendingAfter(int step) const { return start > step || (end >= 0 && end + 1 > step); }
};

// The window of an event section (its framework keys start and duration).
// Throws ConfigError when start + duration, the step at which the event is
// undone, would not be a step number (an int).
inline EventWindow WindowOf(const Params& p) {
  EventWindow w;
  w.start = p.GetInt("start");
  if (!p.Has("duration")) return w;
  const long long undone = static_cast<long long>(w.start) + p.GetInt("duration");
  if (undone > std::numeric_limits<int>::max())
    throw p.Error("duration", "start + duration = " + std::to_string(undone) +
                                  " is beyond the last step a run can have (" +
                                  std::to_string(std::numeric_limits<int>::max()) +
                                  "); leave duration out for an event that lasts for good");
  w.end = static_cast<int>(undone - 1);
  return w;
}

class GIG_API Event : public PluginObject {
 public:
  static constexpr const char* kKind = "event";
  static constexpr int kInterfaceVersion = interface_version::kEvent;

  ~Event() override;
  // Called at every step and phase; acts only when due (it knows its window).
  virtual void Apply(int step, EventPhase phase, State& state) = 0;
  // Checks the event against `state`, which holds the initial state with the
  // foreseeable effects of every earlier event; may record them in `state`.
  // Throws ConfigError when the event cannot happen (e.g. no robot to choose).
  virtual void Preflight(State& state) const { (void)state; }
  // What it hit so far, for the record (for the MAS game {robots, links}).
  virtual Json Targets() const = 0;
};

// An event as composed: its name, plugin and window.
struct ScheduledEvent {
  std::string name;
  std::string plugin;
  EventWindow window;
  std::shared_ptr<Event> event;
};

// The realised events of a run, handed to the dynamics as a collaborator: it
// applies them at every step and phase and does not stop at a fixed point
// while one is pending.
class GIG_API EventSchedule {
 public:
  EventSchedule() = default;
  explicit EventSchedule(std::vector<ScheduledEvent> events) : events_(std::move(events)) {}
  void Apply(int step, EventPhase phase, State& state) const {
    for (const auto& e : events_) e.event->Apply(step, phase, state);
  }
  // Whether an event still has something to do after `step`.
  bool PendingAfter(int step) const {
    for (const auto& e : events_)
      if (e.window.PendingAfter(step)) return true;
    return false;
  }
  const std::vector<ScheduledEvent>& events() const { return events_; }

 private:
  std::vector<ScheduledEvent> events_;
};

}  // namespace gig
