// Figure `connectivity`: λ₂ per step without attack, under the exact worst
// attack and under the greedy attack (when recorded), each realised event's
// window shaded and labelled.
#include <algorithm>

#include "figure.h"
#include "style.h"

namespace gig::plot {

FigureScript ConnectivityFigure(const RunData& run, const FigureOptions&) {
  FigureScript fig;
  fig.name = "connectivity";
  fig.title = "Algebraic connectivity λ₂ per step";
  ScriptBuilder b;
  bool attacked = false, greedy = false;
  double ymax = 0;
  std::vector<std::string> rows;
  for (const auto& s : run.steps) {
    attacked |= s.lambda2_attacked.has_value();
    greedy |= s.lambda2_greedy.has_value();
    ymax = std::max({ymax, s.lambda2, s.lambda2_attacked.value_or(0), s.lambda2_greedy.value_or(0)});
    rows.push_back(std::to_string(s.step) + " " + Num(s.lambda2) + " " +
                   (s.lambda2_attacked ? Num(*s.lambda2_attacked) : "NaN") + " " +
                   (s.lambda2_greedy ? Num(*s.lambda2_greedy) : "NaN"));
  }
  ymax = ymax > 0 ? ymax * 1.25 : 1.0;
  const int first = run.steps.front().step, last = run.steps.back().step;
  std::string labels;
  for (std::size_t e = 0; e < run.events.size(); ++e) {
    const EventInfo& ev = run.events[e];
    const int end = std::min(ev.end.value_or(last), last);
    // The window covers its steps: from just before the first to just after the last.
    const std::string block = "event" + std::to_string(e);
    fig.data += b.Block(block, {Num(ev.start - 0.5) + " " + Num(ymax), Num(end + 0.5) + " " + Num(ymax)});
    b.Element("$" + block + " using 1:2 with filledcurves y1=0 fs transparent solid 0.22 noborder lc rgb '" +
                  std::string(kEventFill) + "' notitle",
              "event " + ev.name);
    if (e == 0)
      b.Element("keyentry with filledcurves fs transparent solid 0.22 noborder lc rgb '" + std::string(kEventFill) +
                    "' title 'event window'",
                "key event window");
    labels += "set label " + std::to_string(e + 1) + " " + GpString(ev.name) + " at " + Num(ev.start - 0.3) +
              ", graph " + Num(0.05 + 0.07 * static_cast<double>(e % 3)) + " left font ',9' front\n";
  }
  fig.data += b.Block("lambda", rows);
  b.Element("$lambda using 1:2 with lines lw 2 lc rgb '#0072b2' title 'λ₂, no attack'", "lambda2");
  if (attacked)
    b.Element("$lambda using 1:3 with lines lw 2 dt (6,3) lc rgb '" + std::string(kAttackColour) +
                  "' title 'λ₂ under the worst attack (exact)'",
              "lambda2 attacked");
  if (greedy)
    b.Element("$lambda using 1:4 with lines lw 1.5 dt (2,2) lc rgb '#7f3c8d' title 'λ₂ under the greedy attack'",
              "lambda2 greedy");
  fig.body = CommonSettings() + labels + "set xrange [" + std::to_string(first) + ":" + std::to_string(last) + "]\n" +
             "set yrange [0:" + Num(ymax) + "]\n" +
             "set xlabel 'step'\nset ylabel 'algebraic connectivity λ₂'\n"
             "set key outside top center horizontal\n" +
             b.Command("plot");
  fig.labels = b.labels();
  return fig;
}

}  // namespace gig::plot
