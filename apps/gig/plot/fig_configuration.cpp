// Figure `configuration`: every robot's trajectory in 3-D, layers in their
// colours at their altitudes, start (open) and end (filled) marked — the
// paper's Fig. 5(a).
#include <algorithm>

#include "figure.h"
#include "style.h"
#include "top_view.h"

namespace gig::plot {

FigureScript ConfigurationFigure(const RunData& run, const FigureOptions& opt) {
  FigureScript fig;
  fig.name = "configuration";
  fig.title = "Trajectories of the robots (start: open marker, end: filled marker)";
  ScriptBuilder b;
  const std::size_t robots = run.robots.size();
  for (std::size_t r = 0; r < robots; ++r) {
    std::vector<std::string> rows;
    for (const auto& s : run.steps)
      rows.push_back(Num(s.positions[r].x) + " " + Num(s.positions[r].y) + " " + Num(s.positions[r].z));
    fig.data += b.Block("traj" + std::to_string(r), rows);
    const int layer = run.robot_layer[r];
    b.Element("$traj" + std::to_string(r) + " using 1:2:3 with lines lw 1.5 lc rgb '" + LayerColour(layer) +
                  "' notitle",
              "trajectory " + run.robots[r]);
  }
  // The legend apart from the data, so that every data element holds data only.
  for (std::size_t l = 0; l < run.layers.size(); ++l)
    b.Element("keyentry with lines lw 1.5 lc rgb '" + LayerColour(static_cast<int>(l)) + "' title " +
                  GpString(run.layers[l].name + " (z = " + Num(run.layers[l].altitude) + " " + opt.length_unit + ")"),
              "key " + run.layers[l].name);
  std::vector<std::string> start, end, names;
  for (std::size_t r = 0; r < robots; ++r) {
    const Point3& a = run.steps.front().positions[r];
    const Point3& z = run.steps.back().positions[r];
    const std::string colour = "0x" + LayerColour(run.robot_layer[r]).substr(1);
    start.push_back(Num(a.x) + " " + Num(a.y) + " " + Num(a.z));
    end.push_back(Num(z.x) + " " + Num(z.y) + " " + Num(z.z) + " " + colour);
    names.push_back(Num(z.x) + " " + Num(z.y) + " " + Num(z.z) + " " + DataText(run.robots[r]));
  }
  fig.data += b.Block("start", start) + b.Block("end", end) + b.Block("names", names);
  b.Element("$start using 1:2:3 with points pt 6 ps 1.6*psc lc rgb '#444444' notitle", "start markers");
  b.Element("keyentry with points pt 6 ps 1.6*psc lc rgb '#444444' title 'start'", "key start");
  b.Element("$end using 1:2:3:4 with points pt 7 ps 1.6*psc lc rgb variable notitle", "end markers");
  b.Element("keyentry with points pt 7 ps 1.6*psc lc rgb '#444444' title 'end'", "key end");
  // The robots the follower's last action removes, at their end points.
  if (!run.steps.back().follower_robots.empty()) {
    std::vector<std::string> attacked;
    for (int r : run.steps.back().follower_robots) {
      const Point3& z = run.steps.back().positions[r];
      attacked.push_back(Num(z.x) + " " + Num(z.y) + " " + Num(z.z));
    }
    fig.data += b.Block("attacked", attacked);
    const std::string marker = "with points pt " + std::to_string(kAttackedRobotPoint) +
                               " ps 2.6*psc lw 2 lc rgb '" + std::string(kAttackColour) + "'";
    b.Element("$attacked using 1:2:3 " + marker + " notitle", "attacked robots");
    b.Element("keyentry " + marker + " title " + GpString("removed robots"),
              "key attacked robots");
  }
  // Robot ids at the end points, while they stay readable.
  if (robots <= 16)
    b.Element("$names using 1:2:3:4 with labels offset char 0.8,0.6 font ',9' tc rgb '#333333' notitle",
              "robot ids");

  double zmax = 0, zmin = 0, x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& s : run.steps)
    for (const auto& p : s.positions) {
      zmax = std::max(zmax, p.z), zmin = std::min(zmin, p.z);
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
  const std::string unit = " (" + opt.length_unit + ")";
  fig.body = CommonSettings() +
             "set view 62, 35, 0.95, 0.9\nset lmargin 9\n"
             "set xyplane at " + Num(zmin) + "\n"
             "set zrange [" + Num(zmin) + ":" + Num(zmax + 0.15 * std::max(1.0, zmax - zmin)) + "]\n"
             "set xlabel " + GpString("x" + unit) + " offset 0,-0.5\n"
             "set ylabel " + GpString("y" + unit) + " offset 0,-0.5\n"
             "set zlabel " + GpString("z" + unit) + " rotate parallel offset 1,0\n"
             "set key at screen 0.01, 0.99 left top vertical Left reverse samplen 1.5\n"
             "set xtics " + Num(NiceStep(x1 - x0, 5)) + "\nset ytics " + Num(NiceStep(y1 - y0, 5)) +
             "\nset ztics " + Num(NiceStep(zmax - zmin, 4)) + "\n" +
             b.Command("splot");
  fig.labels = b.labels();
  return fig;
}

}  // namespace gig::plot
