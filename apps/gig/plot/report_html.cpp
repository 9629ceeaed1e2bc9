#include "report_html.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "figure.h"
#include "svg_text.h"

namespace gig::plot {

namespace fs = std::filesystem;

namespace {

std::string ReadBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string Base64(const std::string& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int k = 3; k >= 0; --k) out += kAlphabet[(v >> (6 * k)) & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string Opt(const std::optional<double>& v) { return v ? Num(*v) : "–"; }

std::string Row(const std::string& key, const std::string& value) {
  return "<tr><th>" + XmlEscape(key) + "</th><td>" + XmlEscape(value) + "</td></tr>\n";
}

std::string Links(const RunData& run, const std::vector<LinkEnds>& links) {
  std::string out;
  for (const auto& l : links) out += (out.empty() ? "" : ", ") + run.robots[l.first] + "–" + run.robots[l.second];
  return out;
}

// A step's follower action: its links, then the robots it removes.
std::string Attack(const RunData& run, const StepData& step) {
  std::string out = Links(run, step.follower_cut);
  if (step.follower_robots.empty()) return out;
  std::string robots;
  for (int r : step.follower_robots) robots += (robots.empty() ? "" : ", ") + run.robots[r];
  return out + (out.empty() ? "" : "; ") + "robots removed: " + robots;
}

std::string Figure(const DrawnFigure& f, const std::string& folder, int index) {
  std::string out = "<figure class=\"gig-figure\" id=\"figure-" + XmlEscape(f.name) + "\">\n";
  for (const auto& file : f.files) {
    const std::string ext = fs::path(file).extension().string();
    if (ext == ".svg")
      out += InlineSvg(ReadBytes(fs::path(folder) / file), "f" + std::to_string(index) + "-") + "\n";
    else if (ext == ".gif")
      out += "<img alt=\"" + XmlEscape(f.title) + "\" src=\"data:image/gif;base64," +
             Base64(ReadBytes(fs::path(folder) / file)) + "\">\n";
  }
  return out + "<figcaption>" + XmlEscape(f.title) + "</figcaption>\n</figure>\n";
}

}  // namespace

// Marks the page with how many figures rendered (data-figures-shown on
// <body>), and says on the console which did not.
const char* const kFigureCheckScript = R"(<script>
window.addEventListener('load', function () {
  var figures = document.querySelectorAll('figure.gig-figure');
  var shown = 0;
  figures.forEach(function (f) {
    var svg = f.querySelector('svg'), img = f.querySelector('img');
    var box = svg ? svg.getBoundingClientRect() : null;
    var ok = svg ? (box.width > 0 && box.height > 0 && svg.querySelector('g') !== null)
                 : (img !== null && img.complete && img.naturalWidth > 0);
    if (ok) { shown++; } else { console.error('figure not shown: ' + f.id); }
  });
  document.body.setAttribute('data-figures-shown', shown + '/' + figures.length);
});
</script>
)";

std::string ReportHtml(const RunData& run, const std::vector<DrawnFigure>& figures, const std::string& folder) {
  const SummaryInfo& s = run.summary;
  const Language& lang = run.language;
  std::string players;
  for (const auto& p : run.players) players += (players.empty() ? "" : ", ") + p;
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>gig run " + XmlEscape(run.path) + "</title>\n<style>\n"
      "body{font-family:'DejaVu Sans',sans-serif;max-width:60rem;margin:2rem auto;padding:0 1rem;color:#222}\n"
      "table{border-collapse:collapse;margin:1rem 0}th,td{border:1px solid #ccc;padding:.25rem .6rem;text-align:left}\n"
      "th{background:#f4f4f4}figure{margin:1.5rem 0}figure svg,figure img{max-width:100%;height:auto;display:block}\n"
      "figcaption{font-size:.9rem;color:#555}pre{background:#f7f7f7;padding:1rem;overflow:auto;font-size:.8rem}\n"
      "</style>\n</head>\n<body>\n"
      "<h1>gig run</h1>\n<p>" + XmlEscape(run.path) + " — gig " + XmlEscape(run.gig_version) + ", status <b>" +
      XmlEscape(run.status) + "</b></p>\n<h2>Summary</h2>\n<table id=\"summary\">\n" +
      Row("steps", std::to_string(s.steps) + (s.converged ? " (converged)" : " (not converged)")) +
      Row("final " + lang.value_symbol + " (" + lang.value_name + ")", Opt(s.value)) +
      Row("final " + lang.value_symbol + " with " + AssessedAction(run), Opt(s.follower_value)) +
      Row(AssessedAction(run) + " at the end",
          run.has_robots ? Attack(run, run.steps.back()) : s.follower_action_text) +
      Row("solves", std::to_string(s.solves)) + Row("solver time (s)", Opt(s.solve_seconds)) +
      Row("wall time (s)", Opt(s.wall_seconds)) + Row("solver failures", std::to_string(s.solver_failures)) +
      Row("players", players) +
      (run.has_robots ? Row("robots / layers / links", std::to_string(run.robots.size()) + " / " +
                                                           std::to_string(run.layers.size()) + " / " +
                                                           std::to_string(run.links.size()))
                      : std::string()) +
      "</table>\n";

  html += "<h2>Events</h2>\n";
  if (run.events.empty()) {
    html += "<p>No realised event in this run.</p>\n";
  } else {
    // Robots and links: the MAS game's events only.
    html += "<table id=\"events\">\n<tr><th>event</th><th>plugin</th><th>steps</th>" +
            std::string(run.has_robots ? "<th>robots</th><th>links</th>" : "") + "<th>" + XmlEscape(lang.value_symbol) +
            " before</th><th>lowest " + XmlEscape(lang.value_symbol) +
            "</th><th>steps to recover</th><th>deficit</th></tr>\n";
    for (const auto& e : run.events) {
      std::string robots;
      for (int r : e.robots) robots += (robots.empty() ? "" : ", ") + run.robots[r];
      const std::string window = std::to_string(e.start) + "–" + (e.end ? std::to_string(*e.end) : "end (for good)");
      html += "<tr><td>" + XmlEscape(e.name) + "</td><td>" + XmlEscape(e.plugin) + "</td><td>" + XmlEscape(window) +
              "</td>" +
              (run.has_robots ? "<td>" + XmlEscape(robots) + "</td><td>" + XmlEscape(Links(run, e.links)) + "</td>"
                              : std::string()) +
              "<td>" + Opt(e.value_before) + "</td><td>" + Opt(e.value_min) + "</td><td>" +
              (e.steps_to_recover ? std::to_string(*e.steps_to_recover) : "never") + "</td><td>" + Opt(e.deficit) +
              "</td></tr>\n";
    }
    html += "</table>\n";
  }
  int index = 0;
  for (const auto& f : figures)
    if (f.name.rfind("resilience-", 0) == 0) html += Figure(f, folder, index++);
  html += "<h2>Figures</h2>\n";
  index = 100;
  for (const auto& f : figures)
    if (f.name.rfind("resilience-", 0) != 0) html += Figure(f, folder, index++);
  html += "<h2>Config as run</h2>\n<p>Every default filled in.</p>\n<pre id=\"config\">" + XmlEscape(run.config_json) +
          "</pre>\n" + kFigureCheckScript + "</body>\n</html>\n";
  return html;
}

}  // namespace gig::plot
