#include "svg_text.h"

#include <regex>
#include <set>

#include "gnuplot.h"

namespace gig::plot {

std::string LabelPlotElements(const std::string& svg, const std::vector<std::string>& labels,
                              const std::string& name) {
  static const std::regex kTitle(R"(<title>gnuplot_plot_([0-9]+)</title>)");
  std::string out;
  std::size_t count = 0, from = 0;
  for (std::sregex_iterator it(svg.begin(), svg.end(), kTitle), end; it != end; ++it) {
    const std::size_t n = std::stoul((*it)[1].str());
    out.append(svg, from, it->position() - from);
    out += "<title>" + XmlEscape(n >= 1 && n <= labels.size() ? labels[n - 1] : (*it)[0].str()) + "</title>";
    from = it->position() + it->length();
    ++count;
  }
  out.append(svg, from, std::string::npos);
  if (count != labels.size())
    throw PlotError("figure " + name + ": gnuplot drew " + std::to_string(count) + " plot elements, expected " +
                    std::to_string(labels.size()));
  return out;
}

std::string InlineSvg(const std::string& svg, const std::string& prefix) {
  const std::size_t start = svg.find("<svg");
  std::string s = start == std::string::npos ? svg : svg.substr(start);
  static const std::regex kId(R"(\bid=(['"])([^'"]+)\1)");
  std::set<std::string> ids;
  for (std::sregex_iterator it(s.begin(), s.end(), kId), end; it != end; ++it) ids.insert((*it)[2].str());
  s = std::regex_replace(s, kId, "id=$1" + prefix + "$2$1");
  // References: href='#id', url(#id).
  static const std::regex kRef(R"((['"(])#([A-Za-z_][-A-Za-z0-9_.:]*))");
  std::string out;
  std::size_t from = 0;
  for (std::sregex_iterator it(s.begin(), s.end(), kRef), end; it != end; ++it) {
    out.append(s, from, it->position() - from);
    const std::string id = (*it)[2].str();
    out += (*it)[1].str() + "#" + (ids.count(id) ? prefix + id : id);
    from = it->position() + it->length();
  }
  out.append(s, from, std::string::npos);
  return out;
}

}  // namespace gig::plot
