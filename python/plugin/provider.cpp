// The python: plugin provider (gig/provider.h) as the bridge library makes
// it: "python:<module>.<Class>" as a follower (PythonAttacker) or a player
// (PythonPlayer) of the MAS game.
#include "gig/provider.h"

#include <set>

#include "gig/error.h"
#include "gig/mas/mas_game.h"
#include "declared_action.h"
#include "gig/mas/attack.h"
#include "jamming_attacker.h"
#include "python_attacker.h"
#include "python_network_attacker.h"
#include "python_class.h"
#include "python_player.h"

namespace gig::python {

namespace {

Schema PlayerKeys() {
  Schema s;
  s.ListOfScalars("controls", ParamType::kString,
                  "the layers (by name) or robots (by id, e.g. ugv.3) this player moves")
      .Required()
      .AsName();
  // The game refuses any move that breaks its rules (gig/move_rules.h); this
  // is the player's share of them, as for mas-operator.
  s.Double("max_move", "dᵧ: the farthest a robot may move in one update; a longer move is "
                       "refused (no limit when absent)")
      .Min(0.0, true)
      .Max(mas::kMaxCoordinate);
  return s;
}

Schema FollowerKeys() {
  Schema s;
  mas::AddJammingParams(s);
  return s;
}

bool ClassFlag(const PyRef& instance, const char* name) {
  py::gil_scoped_acquire gil;
  const py::object value = py::getattr(instance.get(), name, py::bool_(false));
  return py::bool_(value).cast<bool>();
}

class PythonProvider : public PluginProvider {
 public:
  PluginSpec Provide(const std::string& target, const std::string& kind, const std::string& path,
                     int line) const override {
    // No kind: a name looked up alone (gig.describe); the class's methods say.
    const std::string role = kind.empty() ? KindOfClass(target, path, line) : kind;
    const bool follower = role == kind::kFollower;
    if (!follower && role != kind::kPlayer)
      throw ConfigError(path, "python:" + target + ": a Python class can be a follower (an attacker "
                              "of the MAS game) or a player, not a " + role, line);
    const Schema keys = follower ? FollowerKeys() : PlayerKeys();
    auto cls = std::make_shared<PythonClass>(
        ImportClass(target, role, follower ? "best_response" : "update", keys, path, line));
    PluginSpec spec;
    spec.kind = role;
    spec.version = cls->version;
    spec.summary = cls->summary;
    spec.schema = keys;
    const ActionDeclaration declared =
        follower ? DeclaredAction(*cls, path, line) : ActionDeclaration{};
    const bool robots = mas::DeclaresItem(declared, mas::kRobotsItem);
    if (robots)
      spec.schema.ListOfScalars("protected_robots", ParamType::kString,
                                "robots it may not remove (layer names or robot ids)");
    spec.schema.Merge(cls->schema);
    spec.family = "mas";
    const std::string name = "python:" + target;
    if (follower && !IsLinkDefault(declared)) {
      // It declares robots or its own value rule (declared_action.h).
      spec.factory = [cls, name, declared, robots](const CreateContext& ctx) -> std::unique_ptr<PluginObject> {
        const mas::MasGame& game = mas::AsMasGame(ctx.game, name);
        mas::JammingParams p = mas::ParseJammingParams(ctx, game);
        std::set<int> protected_robots;
        if (robots && ctx.params.Has("protected_robots"))
          for (int r : game.ResolveRobots(ctx.params, "protected_robots")) protected_robots.insert(r);
        auto instance = Instantiate(*cls, ctx.params, game);
        const bool exact = ClassFlag(*instance, "exact");
        if (declared.value_rule.empty())
          return std::make_unique<PythonNetworkAttacker>(game.shared_model(), p.budget, std::move(p.targets),
                                                         std::move(protected_robots), declared,
                                                         std::move(instance), name, exact);
        return std::make_unique<PythonRuledNetworkAttacker>(game.shared_model(), p.budget,
                                                            std::move(p.targets), std::move(protected_robots),
                                                            declared, std::move(instance), name, exact);
      };
    } else if (follower) {
      spec.factory = [cls, name](const CreateContext& ctx) -> std::unique_ptr<PluginObject> {
        const mas::MasGame& game = mas::AsMasGame(ctx.game, name);
        mas::JammingParams p = mas::ParseJammingParams(ctx, game);
        auto instance = Instantiate(*cls, ctx.params, game);
        const bool exact = ClassFlag(*instance, "exact");
        return std::make_unique<PythonAttacker>(game.shared_model(), p.budget, std::move(p.targets),
                                                std::move(instance), name, exact);
      };
    } else {
      spec.factory = [cls, name](const CreateContext& ctx) -> std::unique_ptr<PluginObject> {
        const mas::MasGame& game = mas::AsMasGame(ctx.game, name);
        std::vector<int> robots = game.ResolveRobots(ctx.params, "controls");
        if (robots.empty()) throw ctx.params.Error("controls", "a player must control at least one robot");
        return std::make_unique<PythonPlayer>(game.shared_model(), std::move(robots),
                                              Instantiate(*cls, ctx.params, game), name);
      };
    }
    return spec;
  }
};

}  // namespace

}  // namespace gig::python

// Called by the provider plugin (loader.cpp) once it has made sure that
// Python's C API is in the process.
extern "C" __attribute__((visibility("default"))) gig::PluginProvider* gig_python_make_provider() {
  return new gig::python::PythonProvider();
}
