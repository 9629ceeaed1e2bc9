#include "top_view.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "style.h"

namespace gig::plot {

namespace {

bool Contains(const std::vector<LinkEnds>& list, const RunData& run, int link) {
  for (const auto& ends : list)
    if (run.FindLink(ends) == link) return true;
  return false;
}

// Whether `link` goes with a robot of `removed` (the follower removes it).
bool RemovedWith(const std::vector<int>& removed, const LinkInfo& link) {
  return std::find(removed.begin(), removed.end(), link.robots.first) != removed.end() ||
         std::find(removed.begin(), removed.end(), link.robots.second) != removed.end();
}

}  // namespace

Bounds PlaneBounds(const RunData& run, std::size_t first, std::size_t last) {
  Bounds b{INFINITY, -INFINITY, INFINITY, -INFINITY};
  for (std::size_t s = first; s <= last && s < run.steps.size(); ++s)
    for (const auto& p : run.steps[s].positions) {
      b.x0 = std::min(b.x0, p.x), b.x1 = std::max(b.x1, p.x);
      b.y0 = std::min(b.y0, p.y), b.y1 = std::max(b.y1, p.y);
    }
  const double margin = 0.12 * std::max({b.x1 - b.x0, b.y1 - b.y0, 1.0});
  return {b.x0 - margin, b.x1 + margin, b.y0 - margin, b.y1 + margin};
}

void AddTopView(const RunData& run, std::size_t step_index, const std::string& tag, bool run_legend, bool dashes,
                std::string& data, ScriptBuilder& b) {
  // Without dash patterns (gnuplot's GIF terminal draws every line solid) the
  // anticipated cut takes its own colour and cross-layer links a lighter grey.
  const std::string cut_style = dashes ? "lc rgb '" + std::string(kAttackColour) + "' dt (6,4)"
                                       : "lc rgb '" + std::string(kCutColourSolid) + "'";
  const std::string cross_style = dashes ? "lc rgb '" + std::string(kCrossLinkColour) + "' dt (2,3)"
                                         : "lc rgb '#c8c8c8'";
  const StepData& step = run.steps[step_index];
  const auto& x = step.positions;
  double wmax = 0;
  for (double w : step.weights) wmax = std::max(wmax, w);

  std::vector<std::string> link_rows;
  for (const auto& link : run.links) {
    const Point3& a = x[link.robots.first];
    const Point3& c = x[link.robots.second];
    link_rows.push_back(Num(a.x) + " " + Num(a.y) + " " + Num(c.x - a.x) + " " + Num(c.y - a.y));
  }
  data += b.Block("links" + tag, link_rows);
  // The legend: each kind of link of this step, or of the whole run (the
  // same legend in every frame of an animation).
  bool cross = false, prot = false, cut = false, jam = false;
  for (const auto& l : run.links) cross |= l.cross_layer, prot |= l.is_protected;
  for (std::size_t i = 0; i < run.steps.size(); ++i)
    if (run_legend || i == step_index)
      cut |= !run.steps[i].follower_cut.empty() || !run.steps[i].follower_robots.empty(),
          jam |= !run.steps[i].jammed.empty();
  auto key = [&](const std::string& style, const std::string& title) {
    b.Element("keyentry with lines " + style + " title " + GpString(title), "key " + title);
  };
  key("lc rgb '#555555' lw 3", "in-layer");
  if (cross) key(cross_style + " lw 2", "cross-layer");
  if (prot) key("lc rgb '" + std::string(kProtectedColour) + "' lw 3", "protected");
  if (cut) key(cut_style + " lw 3", AssessedAction(run));
  if (jam) key("lc rgb '" + std::string(kAttackColour) + "' lw 4", "jammed");
  for (std::size_t k = 0; k < run.links.size(); ++k) {
    const LinkInfo& link = run.links[k];
    const double w = step.weights.empty() || wmax <= 0 ? 0.5 : step.weights[k] / wmax;
    const double lw = 0.4 + 3.6 * w;
    std::string style;
    if (Contains(step.jammed, run, static_cast<int>(k))) {
      style = "lc rgb '" + std::string(kAttackColour) + "' dt 1 lw " + Num(std::max(lw, 3.0));
      
    } else if (Contains(step.follower_cut, run, static_cast<int>(k)) ||
               RemovedWith(step.follower_robots, link)) {
      style = cut_style + " lw " + Num(std::max(lw, 2.0));
      
    } else if (link.is_protected) {
      style = "lc rgb '" + std::string(kProtectedColour) + "' dt 1 lw " + Num(lw);
      
    } else if (link.cross_layer) {
      style = cross_style + " lw " + Num(lw);
      
    } else {
      const int layer = run.robot_layer[link.robots.first];
      style = "lc rgb '" + LayerColour(layer) + "' dt 1 lw " + Num(lw);
      
    }
    b.Element("$links" + tag + " using 1:2:3:4 every ::" + std::to_string(k) + "::" + std::to_string(k) +
                  " with vectors nohead " + style + " notitle",
              "link " + run.robots[link.robots.first] + "-" + run.robots[link.robots.second]);
  }
  for (std::size_t l = 0; l < run.layers.size(); ++l) {
    std::vector<std::string> rows;
    for (int r : run.layers[l].robots) rows.push_back(Num(x[r].x) + " " + Num(x[r].y) + " " + DataText(run.robots[r]));
    const std::string name = "layer" + std::to_string(l) + tag;
    data += b.Block(name, rows);
    b.Element("$" + name + " using 1:2 with points pt " + std::to_string(LayerPointType(static_cast<int>(l))) +
                  " ps 1.8*psc lc rgb '" + LayerColour(static_cast<int>(l)) + "' notitle",
              "robots " + run.layers[l].name);
    b.Element("keyentry with points pt " + std::to_string(LayerPointType(static_cast<int>(l))) + " ps 1.8*psc lc rgb '" +
                  LayerColour(static_cast<int>(l)) + "' title " + GpString(run.layers[l].name),
              "key " + run.layers[l].name);
    // Seen from above, a robot of one layer may stand right over one of
    // another: each layer's ids sit on their own line beside the point
    // (layer 0 above, layer 1 below, ...), so they never run together.
    if (run.robots.size() <= 16)
      b.Element("$" + name + " using 1:2:3 with labels left offset char 0.9," +
                    Num(0.7 - 1.1 * static_cast<double>(l % 4)) + " font ',9' tc rgb '#333333' notitle",
                "robot ids " + run.layers[l].name);
  }
  auto ring = [&](const std::vector<int>& robots, const std::string& what, int pt) {
    if (robots.empty()) return;
    std::vector<std::string> rows;
    for (int r : robots) rows.push_back(Num(x[r].x) + " " + Num(x[r].y));
    data += b.Block(what + tag, rows);
    b.Element("$" + what + tag + " using 1:2 with points pt " + std::to_string(pt) + " ps 2.6*psc lw 2 lc rgb '" +
                  std::string(kAttackColour) + "' notitle",
              what + " robots");
    b.Element("keyentry with points pt " + std::to_string(pt) + " ps 2.6*psc lw 2 lc rgb '" + std::string(kAttackColour) +
                  "' title " + GpString(what),
              "key " + what);
  };
  ring(step.spoofed, "spoofed", 6);
  ring(step.failed, "failed", 2);
  // The robots the follower's action removes (its links go with them, drawn
  // as its cut): a square of their own in the legend, for this step or, with
  // `run_legend`, whenever the run has one.
  bool attacked = false;
  for (std::size_t i = 0; i < run.steps.size(); ++i)
    if (run_legend || i == step_index) attacked |= !run.steps[i].follower_robots.empty();
  if (attacked) {
    std::vector<std::string> rows;
    for (int r : step.follower_robots) rows.push_back(Num(x[r].x) + " " + Num(x[r].y));
    if (rows.empty()) rows.push_back("NaN NaN");  // a frame without one keeps the legend
    data += b.Block("attacked" + tag, rows);
    b.Element("$attacked" + tag + " using 1:2 with points pt " + std::to_string(kAttackedRobotPoint) +
                  " ps 2.8*psc lw 2 lc rgb '" + std::string(kAttackColour) + "' notitle",
              "attacked robots");
    b.Element("keyentry with points pt " + std::to_string(kAttackedRobotPoint) + " ps 2.8*psc lw 2 lc rgb '" +
                  std::string(kAttackColour) + "' title " + GpString("removed robots"),
              "key attacked robots");
  }
}

std::string TopViewAxes(const Bounds& bounds, const FigureOptions& opt) {
  const std::string unit = " (" + opt.length_unit + ")";
  return CommonSettings() + "set size ratio -1\n" + "set xrange [" + Num(bounds.x0) + ":" + Num(bounds.x1) + "]\n" +
         "set yrange [" + Num(bounds.y0) + ":" + Num(bounds.y1) + "]\n" + "set xlabel " + GpString("x" + unit) +
         "\nset ylabel " + GpString("y" + unit) + "\nset xtics " + Num(NiceStep(bounds.x1 - bounds.x0, 6)) +
         "\nset ytics " + Num(NiceStep(bounds.y1 - bounds.y0, 6)) + "\nset key outside right top vertical Left reverse samplen 1 spacing 1 width -1 title 'width ∝ weight' font ',9'\n";
}

}  // namespace gig::plot
