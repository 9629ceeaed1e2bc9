// A well-formed test plugin library: a solver and a plugin of a custom kind.
#include <memory>

#include "gig/plugin.h"
#include "gig/solver.h"

namespace {

class EchoSolver : public gig::ConicSolver {
 public:
  explicit EchoSolver(double scale) : scale_(scale) {}
  // Returns y = scale · c, "optimal": enough to prove the object works.
  gig::SolveResult Solve(const gig::ConvexProgram& program) override {
    gig::SolveResult result;
    result.status = gig::SolveStatus::kOptimal;
    result.solver_code = 0;
    result.solver_message = "echo";
    result.y = scale_ * program.objective();
    result.objective = program.objective().dot(result.y);
    return result;
  }

 private:
  double scale_;
};

class Widget : public gig::PluginObject {
 public:
  virtual int Spin() const { return 42; }
};

gig::Manifest BuildManifest() {
  gig::Manifest manifest;
  manifest.library = "gig-test-good";

  gig::PluginSpec echo;
  echo.name = "test-echo-solver";
  echo.kind = gig::kind::kSolver;
  echo.version = "1.0.0";
  echo.summary = "returns scale times the objective vector (tests only)";
  echo.schema.Double("scale", "factor applied to the objective").Default(1.0);
  echo.schema.Int("iterations", "reported iteration count").Default(1).Min(0);
  echo.factory = [](const gig::CreateContext& context) {
    double scale = context.params.Has("scale")
                       ? context.params.GetDouble("scale")
                       : 1.0;
    return std::make_unique<EchoSolver>(scale);
  };
  manifest.plugins.push_back(std::move(echo));

  gig::PluginSpec widget;
  widget.name = "test-widget";
  widget.kind = "widget";
  widget.version = "0.1.0";
  widget.summary = "a plugin of a kind the framework does not know";
  widget.factory = [](const gig::CreateContext&) {
    return std::make_unique<Widget>();
  };
  manifest.plugins.push_back(std::move(widget));
  return manifest;
}

}  // namespace

GIG_PLUGIN_MANIFEST(BuildManifest)
