// Figure `animation`: one GIF frame per recorded step, the top view of that
// step (the follower's cut, jammed links and spoofed robots highlighted
// where they occur).
#include "figure.h"
#include "style.h"
#include "top_view.h"

namespace gig::plot {

FigureScript AnimationFigure(const RunData& run, const FigureOptions& opt) {
  FigureScript fig;
  fig.name = "animation";
  fig.title = "The run, one frame per step";
  fig.animation = true;
  const Bounds bounds = PlaneBounds(run, 0, run.steps.size() - 1);
  fig.body = TopViewAxes(bounds, opt);
  const int last = run.steps.back().step;
  for (std::size_t i = 0; i < run.steps.size(); ++i) {
    const StepData& s = run.steps[i];
    ScriptBuilder b;
    const std::string tag = "_" + std::to_string(i);
    AddTopView(run, i, tag, true, false, fig.data, b);
    std::string title = "step " + std::to_string(s.step) + " / " + std::to_string(last) + "   " +
                        run.language.value_symbol + " = " + Num(s.value);
    if (s.follower_value) title += ", with the " + run.language.follower_action + " " + Num(*s.follower_value);
    std::string events;
    for (const auto& e : s.active_events) events += " " + PlainText(e, 24);
    // The names as safe literals, the line break as gnuplot's own "\n".
    fig.body += "set title " + GpString(title) +
                (events.empty() ? "" : " . \"\\n\" . " + GpString(PlainText("events:" + events, 80))) +
                " font ',11'\n" + b.Command("plot");
  }
  return fig;
}

}  // namespace gig::plot
