// Figure `players`: each player's value per step, from its moves (a step
// where it skipped or did not move leaves a gap). The same for every game.
#include <algorithm>

#include "figure.h"
#include "style.h"

namespace gig::plot {

FigureScript PlayersFigure(const RunData& run, const FigureOptions&) {
  FigureScript fig;
  fig.name = "players";
  fig.title = "Each player’s value per step (its move’s value; gaps: no move)";
  ScriptBuilder b;
  std::vector<std::string> rows;
  double ymin = 0, ymax = 0;
  for (const auto& s : run.steps) {
    std::string row = std::to_string(s.step);
    for (const auto& v : s.player_values) {
      row += " " + (v ? Num(*v) : std::string("NaN"));
      if (v) ymin = std::min(ymin, *v), ymax = std::max(ymax, *v);
    }
    rows.push_back(row);
  }
  ymax = ymax > 0 ? ymax * 1.15 : 1.0;
  ymin = ymin < 0 ? ymin * 1.15 : 0.0;
  fig.data += b.Block("players", rows);
  for (std::size_t p = 0; p < run.move_players.size(); ++p) {
    const std::string colour = SeriesColour(static_cast<int>(p));
    const std::string style = " with linespoints lw 1.5 pt 7 ps 0.5*psc lc rgb '" + colour + "'";
    // The legend apart from the data, so that the data element holds one point per move.
    b.Element("$players using 1:" + std::to_string(2 + p) + style + " notitle", "player " + run.move_players[p]);
    b.Element("keyentry" + style + " title " + GpString(run.move_players[p]), "key player " + run.move_players[p]);
  }
  // A run without a move (one step, or every player skipped): the axes alone.
  if (b.empty()) b.Element("NaN notitle", "no player moved");
  const int first = run.steps.front().step, last = run.steps.back().step;
  fig.body = CommonSettings() + "set xrange [" + std::to_string(first) + ":" + std::to_string(std::max(last, first + 1)) +
             "]\n" + "set yrange [" + Num(ymin) + ":" + Num(ymax) + "]\n" +
             "set xlabel 'step'\nset ylabel 'value of the player’s move'\n"
             "set key outside top center horizontal reverse Left\n" +
             b.Command("plot");
  fig.labels = b.labels();
  return fig;
}

}  // namespace gig::plot
