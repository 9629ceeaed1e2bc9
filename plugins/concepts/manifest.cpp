// The solution-concept plugin library: nash and stackelberg.
#include "nash/nash.h"
#include "stackelberg/stackelberg.h"

namespace {

gig::Manifest BuildManifest() {
  using namespace gig;
  Manifest m;
  m.library = "gig-concepts";
  m.plugins.push_back(PluginSpec{
      "nash", kind::kConcept, "1.0.0",
      "best-response dynamics among players at their own periods (paper Algorithm 1)",
      concepts::Nash::ParamSchema(), [](const CreateContext& ctx) -> std::unique_ptr<PluginObject> {
        Params s = ctx.params.Child("schedule");
        return std::make_unique<concepts::Nash>(s.GetString("order") == "sequential",
                                                s.GetDouble("tolerance"), s.GetInt("max_steps"));
      }});
  m.plugins.push_back(PluginSpec{
      "stackelberg", kind::kConcept, "1.0.0",
      "leader's robust best response against the follower it anticipates",
      concepts::Stackelberg::ParamSchema(),
      &concepts::Stackelberg::Create});
  return m;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
