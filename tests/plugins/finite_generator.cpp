// A generator for the sweep tests: a random two-player finite game (the
// finite family's own seeded `generate`) played by fictitious play. Small
// and fast, so that a sweep of many seeds runs in a second.
#include <memory>

#include "gig/generator.h"
#include "gig/plugin.h"

namespace {

class FiniteGenerator : public gig::Generator {
 public:
  FiniteGenerator(int actions, int max_steps, double tolerance)
      : actions_(actions), max_steps_(max_steps), tolerance_(tolerance) {}
  gig::Json Generate(std::uint64_t seed) const override {
    gig::Json doc;
    doc["model"] = {{"game", "finite"},
                    {"generate", {{"kind", "random"}, {"actions", {actions_, actions_}}, {"seed", seed}}}};
    doc["game"] = {{"concept", "fictitious-play"},
                   {"schedule", {{"tolerance", tolerance_}, {"max_steps", max_steps_}}},
                   {"players", gig::Json::array({{{"name", "row"}, {"plugin", "finite-player"}},
                                                 {{"name", "col"}, {"plugin", "finite-player"}}})}};
    return doc;
  }

 private:
  int actions_, max_steps_;
  double tolerance_;
};

gig::Manifest BuildManifest() {
  gig::Manifest manifest;
  manifest.library = "gig-test-finite-generator";
  gig::PluginSpec spec;
  spec.name = "test-finite-generator";
  spec.kind = gig::kind::kGenerator;
  spec.version = "1.0.0";
  spec.summary = "a random two-player finite game under fictitious play (tests only)";
  spec.schema.Int("actions", "actions of each player").Default(3).Min(1).Max(20);
  spec.schema.Int("max_steps", "rounds of fictitious play").Default(50).Min(1);
  spec.schema.Double("tolerance", "NashConv at which play has converged").Default(1e-3).Min(0);
  spec.factory = [](const gig::CreateContext& ctx) -> std::unique_ptr<gig::PluginObject> {
    return std::make_unique<FiniteGenerator>(ctx.params.GetInt("actions"), ctx.params.GetInt("max_steps"),
                                             ctx.params.GetDouble("tolerance"));
  };
  manifest.plugins.push_back(std::move(spec));
  return manifest;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
