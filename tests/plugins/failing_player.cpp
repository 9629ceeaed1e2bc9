// A player that stays put and throws on its N-th update (parameter
// `fail_at_call`), to test that a run that breaks keeps what it recorded.
#include <memory>
#include <stdexcept>

#include "gig/player.h"
#include "gig/plugin.h"

namespace {

class Stay : public gig::Move {
 public:
  void ApplyTo(gig::State&) const override {}
  double Size() const override { return 0.0; }
  gig::Json ToJson() const override { return gig::Json::object(); }
};

class FailingPlayer : public gig::Player {
 public:
  explicit FailingPlayer(int fail_at) : fail_at_(fail_at) {}
  gig::Response BestResponse(const gig::State&,
                             const std::vector<std::shared_ptr<const gig::Action>>&,
                             gig::Solver&) override {
    if (++calls_ == fail_at_) throw std::runtime_error("test player failed on purpose");
    gig::Response r;
    r.move = std::make_shared<Stay>();
    r.solve.status = gig::SolveStatus::kOptimal;
    return r;
  }

 private:
  int fail_at_;
  int calls_ = 0;
};

gig::Manifest BuildManifest() {
  gig::Manifest manifest;
  manifest.library = "gig-test-failing-player";
  gig::PluginSpec spec;
  spec.name = "test-failing-player";
  spec.kind = gig::kind::kPlayer;
  spec.version = "1.0.0";
  spec.summary = "stays, and throws on its fail_at_call-th update";
  spec.schema.Int("fail_at_call", "the update that throws").Default(1).Min(1);
  spec.factory = [](const gig::CreateContext& ctx) -> std::unique_ptr<gig::PluginObject> {
    return std::make_unique<FailingPlayer>(ctx.params.GetInt("fail_at_call"));
  };
  manifest.plugins.push_back(std::move(spec));
  return manifest;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
