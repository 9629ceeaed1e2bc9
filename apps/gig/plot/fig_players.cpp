// Figure `players`: each player's value per step, from its moves (a step
// where it skipped or did not move leaves a gap; the first kMaxDrawnSeries
// players). The same for every game.
#include <algorithm>

#include "figure.h"
#include "style.h"

namespace gig::plot {

FigureScript PlayersFigure(const RunData& run, const FigureOptions&) {
  FigureScript fig;
  fig.name = "players";
  fig.title = "Each player’s value per step (its move’s value; gaps: no move)";
  ScriptBuilder b;
  double ymin = 0, ymax = 0;
  const std::size_t drawn = std::min(run.move_players.size(), kMaxDrawnSeries);
  const auto rows = SeriesRows(run, &StepData::player_values, drawn, ymin, ymax);
  ymax = ymax > 0 ? ymax * 1.15 : 1.0;
  ymin = ymin < 0 ? ymin * 1.15 : 0.0;
  for (std::size_t p = 0; p < drawn; ++p) {
    if (rows[p].empty()) continue;
    const std::string block = "player" + std::to_string(p);
    fig.data += b.Block(block, rows[p]);
    const std::string style =
        " with linespoints lw 1.5 pt 7 ps 0.5*psc lc rgb '" + SeriesColour(static_cast<int>(p)) + "'";
    // The legend apart from the data, so that the data element holds one point per move.
    b.Element("$" + block + " using 1:2" + style + " notitle", "player " + run.move_players[p]);
    b.Element("keyentry" + style + " title " + GpString(run.move_players[p]), "key player " + run.move_players[p]);
  }
  // A run without a move (one step, or every player skipped): the axes alone.
  if (b.empty()) b.Element("NaN notitle", "no player moved");
  const int first = run.steps.front().step, last = run.steps.back().step;
  fig.body = CommonSettings() + StepRange(first, last) + "set yrange [" + Num(ymin) + ":" + Num(ymax) + "]\n" +
             "set xlabel 'step'\nset ylabel 'value of the player’s move'\n"
             "set key outside top center horizontal reverse Left\n" +
             b.Command("plot");
  fig.labels = b.labels();
  return fig;
}

}  // namespace gig::plot
