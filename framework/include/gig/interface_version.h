// The version of each interface that crosses the plugin boundary, as
// gz-plugin versions its interfaces: a plugin records, per plugin, the
// version of its kind's interface it was built against (PluginSpec), and the
// registry refuses only the plugins whose interface changed since. Bump one
// number when that interface (its header and the types it passes) changes
// layout or meaning; the manifest structures themselves (Manifest,
// PluginSpec, Params, Schema) are versioned by GIG_MANIFEST_ABI_VERSION
// (plugin.h).
#pragma once

#include <string_view>

namespace gig::interface_version {

inline constexpr int kGame = 4;      // game.h: Game, State, Move, Action (4: StateFromRecord)
inline constexpr int kPlayer = 4;    // player.h (4: CertifiableValue)
inline constexpr int kFollower = 4;  // follower.h, attacker.h (4: ActionDeclaration)
inline constexpr int kSolver = 3;    // solver.h, convex_program.h, nonlinear_program.h
inline constexpr int kConcept = 5;   // concept.h (5: PlayerNode::follower_game, decisions, solver)
inline constexpr int kEvent = 3;     // event.h
inline constexpr int kGenerator = 1; // generator.h
inline constexpr int kProvider = 1;  // provider.h

// The framework's version of a framework kind's interface ("game", "player",
// "follower", "solver", "concept", "event", "generator", "provider"); 0 for a family's own kind, whose
// version its family's header states.
// Inline: a plugin stamps the versions it was compiled against (plugin.h).
constexpr int Of(std::string_view kind) {
  if (kind == "game") return kGame;
  if (kind == "player") return kPlayer;
  if (kind == "follower") return kFollower;
  if (kind == "solver") return kSolver;
  if (kind == "concept") return kConcept;
  if (kind == "event") return kEvent;
  if (kind == "generator") return kGenerator;
  if (kind == "provider") return kProvider;
  return 0;
}

}  // namespace gig::interface_version
