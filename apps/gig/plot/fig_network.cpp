// Figure `network`: the final configuration seen from above (top_view.h).
#include "figure.h"
#include "style.h"
#include "top_view.h"

namespace gig::plot {

FigureScript NetworkFigure(const RunData& run, const FigureOptions& opt) {
  FigureScript fig;
  fig.name = "network";
  const std::size_t last = run.steps.size() - 1;
  fig.title = "Final network (step " + std::to_string(run.steps[last].step) +
              ") seen from above; link width proportional to its weight";
  ScriptBuilder b;
  AddTopView(run, last, "", false, true, fig.data, b);
  fig.body = TopViewAxes(PlaneBounds(run, last, last), opt) +
             "set title " + GpString("step " + std::to_string(run.steps[last].step) + ", " +
                                     run.language.value_symbol + " = " + Num(run.steps[last].value)) +
             " font ',10'\n" +
             b.Command("plot");
  fig.labels = b.labels();
  return fig;
}

}  // namespace gig::plot
