// MasGame::RestoreState: the state a recorded step describes (positions,
// jammed and hardened links, lost and spoofed robots, as Describe writes them), checked
// as untrusted input.
#include <cmath>
#include <string>

#include "gig/error.h"
#include "gig/mas/mas_game.h"
#include "gig/text.h"

namespace gig::mas {

namespace {

std::string At(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

const Json& Get(const Json& obj, const std::string& path, const char* key) {
  if (!obj.is_object() || !obj.contains(key))
    throw ConfigError(path + "." + key, "missing");
  return obj[key];
}

int Robot(const Model& model, const Json& id, const std::string& path) {
  const int r = id.is_string() ? model.FindRobot(id.get<std::string>()) : -1;
  if (r < 0) throw ConfigError(path, "expected a robot id of the model, got " + Printable(id.dump().substr(0, 60)));
  return r;
}

// A list of robot ids, absent meaning none.
std::vector<int> Robots(const Model& model, const Json& record, const std::string& path,
                        const char* key) {
  std::vector<int> robots;
  if (!record.contains(key)) return robots;
  const Json& list = record[key];
  if (!list.is_array()) throw ConfigError(path + "." + key, "expected a list of robot ids");
  for (std::size_t i = 0; i < list.size(); ++i)
    robots.push_back(Robot(model, list[i], At(path + "." + key, i)));
  return robots;
}

// A list of links [id, id], absent meaning none.
std::vector<int> Links(const Model& model, const Json& record, const std::string& path,
                       const char* key) {
  std::vector<int> links;
  if (!record.contains(key)) return links;
  const Json& list = record[key];
  const std::string where = path + "." + key;
  if (!list.is_array()) throw ConfigError(where, "expected a list of links [id, id]");
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string at = At(where, k);
    if (!list[k].is_array() || list[k].size() != 2) throw ConfigError(at, "expected a link [id, id]");
    const int link = model.FindLink(Robot(model, list[k][0], At(at, 0)), Robot(model, list[k][1], At(at, 1)));
    if (link < 0) throw ConfigError(at, "there is no such link in the model");
    links.push_back(link);
  }
  return links;
}

}  // namespace

std::unique_ptr<State> MasGame::RestoreState(const Json& record, const std::string& path) const {
  const Model& m = *model_;
  const std::string where = path + ".positions";
  const Json& positions = Get(record, path, "positions");
  if (!positions.is_array() || positions.size() != static_cast<std::size_t>(m.num_robots()))
    throw ConfigError(where, "expected one position per robot (" + std::to_string(m.num_robots()) + ")");
  Eigen::MatrixXd x(m.num_robots(), 3);
  for (int i = 0; i < m.num_robots(); ++i) {
    const Json& p = positions[static_cast<std::size_t>(i)];
    const std::string at = At(where, static_cast<std::size_t>(i));
    if (!p.is_array() || p.size() != 3) throw ConfigError(at, "expected [x, y, z]");
    for (int c = 0; c < 3; ++c) {
      const Json& v = p[static_cast<std::size_t>(c)];
      if (!v.is_number() || !std::isfinite(v.get<double>()) || std::abs(v.get<double>()) > kMaxCoordinate)
        throw ConfigError(At(at, static_cast<std::size_t>(c)),
                          "expected a finite coordinate of at most 1e6 in absolute value");
      x(i, c) = v.get<double>();
    }
    // Robots keep their layer's altitude (they move in x, y only).
    const double altitude = m.layers()[m.layer_of(i)].altitude;
    if (std::abs(x(i, 2) - altitude) > 1e-9 * std::max(1.0, std::abs(altitude)))
      throw ConfigError(At(at, 2), "expected the altitude of robot " + m.robot_ids()[i] + "'s layer, " +
                                       detail::ShortestDouble(altitude));
  }
  auto state = std::make_unique<MasState>(x);
  for (int link : Links(m, record, path, "jammed")) state->jammed().insert(link);
  for (int link : Links(m, record, path, "hardened")) state->hardened().insert(link);
  for (int r : Robots(m, record, path, "failed")) state->failed().insert(r);
  for (int r : Robots(m, record, path, "spoofed")) state->pinned().insert(r);
  return state;
}

}  // namespace gig::mas
