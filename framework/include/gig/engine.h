// The composition engine: reads the games-in-games tree from a document,
// validates all of it before any plugin object is made, builds it from
// plugins, and runs it.
//
//   model:  {game: <game plugin>, ...}                the game family's model
//   game:   {concept: <dynamics concept>, ..., players: [...]}
//     players[i]: {name, plugin: <player>, period, ...,
//                  anticipates: none | {concept: <subgame concept>, ...,
//                                       follower: {plugin: <follower>, ...}}}
//   solver: {plugin: <solver>, ...}   (default: the default of the game's solver family)
//   events: [{plugin: <event>, name, start, duration, ...}, ...]   (realised attacks)
//   assess: {plugin: <follower>, ...}   (optional) the follower recorded per step
//   compare: [{name, plugin: <follower>, ...}, ...]   more followers recorded per step
//   verify: false | true   certify the final state (gig/certificate.h), recorded in run.json
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gig/concept.h"
#include "gig/config.h"
#include "gig/event.h"
#include "gig/game.h"
#include "gig/registry.h"
#include "gig/solver.h"

namespace gig {

struct Composition {
  std::shared_ptr<Game> game;
  std::shared_ptr<DynamicsConcept> dynamics;
  std::vector<PlayerNode> players;
  std::shared_ptr<Solver> solver;
  // The follower whose best response is recorded at every step: `assess`
  // when given, else the first follower any player anticipates; null when
  // there is neither.
  std::shared_ptr<Follower> assessor;
  // Further followers recorded at every step under their own names (e.g. a
  // greedy heuristic beside the exact assessor); they never act on the run.
  struct Compared {
    std::string name;
    std::shared_ptr<Follower> follower;
  };
  std::vector<Compared> compared;
  // The realised events, in config order, and as the dynamics is handed them.
  std::vector<ScheduledEvent> events;
  EventSchedule schedule;
  // Said once at the start of a run (stderr and run.json "notes"), e.g. parts
  // of the state that no player controls.
  std::vector<std::string> notes;
  bool verify = false;  // certify the final state at the end of the run
  Json config;   // the document as run, every default filled in
  Json plugins;  // name, kind, version and library of every plugin used
};

// Throws ConfigError (bad document, e.g. two players controlling the same
// part of the state) or PluginError (a plugin misbehaved).
Composition Compose(const Registry& registry, const Document& document);

// The schema of the document's top level (for docs and `gig config`).
Schema TopLevelSchema();

}  // namespace gig
