#include "sweep_check_share.h"

#include <algorithm>

#include "gig/error.h"

namespace gig::sweep {

CheckShare CheckShareOf(const SweepPlan& plan, const PointMaker& maker, const Registry& registry, int rank,
                        int ranks) {
  CheckShare share;
  for (std::size_t i = static_cast<std::size_t>(rank); i < plan.points.size(); i += static_cast<std::size_t>(ranks)) {
    CheckShare::Failure failure;
    failure.index = i;
    try {
      share.points.push_back(CheckPoint(plan, maker, registry, plan.points[i]));
      share.indices.push_back(i);
      continue;
    } catch (const ConfigError& e) {
      failure.kind = "config";
      failure.path = e.path();
      failure.message = e.message();
      failure.line = e.line();
      failure.file = e.file();
    } catch (const PluginError& e) {
      failure.kind = "plugin";
      failure.message = e.what();
    } catch (const std::exception& e) {
      failure.kind = "error";
      failure.message = e.what();
    }
    share.failure = std::move(failure);
    break;  // as CheckPoints: nothing after the first bad point is checked
  }
  return share;
}

CheckShare FailedShare(int rank, std::string message) {
  CheckShare share;
  share.failure.emplace();
  share.failure->index = static_cast<std::size_t>(rank);
  share.failure->kind = "error";
  share.failure->message = std::move(message);
  return share;
}

std::string ShareText(const CheckShare& share) {
  Json points = Json::array();
  for (std::size_t k = 0; k < share.points.size(); ++k) {
    const CheckedPoint& c = share.points[k];
    points.push_back({{"index", share.indices[k]},
                      {"config_hash", c.config_hash},
                      {"config", c.config},
                      {"plugins", c.plugins},
                      {"warnings", c.warnings},
                      {"follower_words", c.follower_words}});
  }
  Json out = {{"points", std::move(points)}, {"failure", nullptr}};
  if (share.failure) {
    const auto& f = *share.failure;
    out["failure"] = {{"index", f.index}, {"kind", f.kind},  {"path", f.path},
                      {"message", f.message}, {"file", f.file}, {"line", f.line}};
  }
  // A config's text that is not UTF-8 must not stop the message.
  return out.dump(-1, ' ', false, Json::error_handler_t::replace);
}

CheckShare ShareFromText(const std::string& text) {
  CheckShare share;
  try {
    const Json in = Json::parse(text);
    for (const Json& p : in.at("points")) {
      share.indices.push_back(p.at("index").get<std::size_t>());
      share.points.push_back({p.at("config_hash").get<std::string>(), p.at("config"), p.at("plugins"),
                              p.at("warnings").get<std::vector<std::string>>(),
                              p.at("follower_words").get<std::string>()});
    }
    if (const Json& f = in.at("failure"); !f.is_null())
      share.failure = CheckShare::Failure{f.at("index").get<std::size_t>(), f.at("kind").get<std::string>(),
                                          f.at("path").get<std::string>(),  f.at("message").get<std::string>(),
                                          f.at("file").get<std::string>(),  f.at("line").get<int>()};
  } catch (const Json::exception& e) {
    throw Error(std::string("gig sweep: a rank's check of its points came back unreadable: ") + e.what());
  }
  return share;
}

std::vector<CheckedPoint> MergeShares(std::vector<CheckShare> shares, std::size_t points) {
  const CheckShare::Failure* first = nullptr;
  for (const CheckShare& s : shares)
    if (s.failure && (!first || s.failure->index < first->index)) first = &*s.failure;
  if (first) {
    if (first->kind == "config") throw ConfigError(first->path, first->message, first->line, first->file);
    if (first->kind == "plugin") throw PluginError(first->message);
    throw Error(first->message);
  }
  std::vector<std::optional<CheckedPoint>> merged(points);
  for (CheckShare& s : shares)
    for (std::size_t k = 0; k < s.points.size(); ++k) {
      const std::size_t i = s.indices[k];
      if (i >= points || merged[i]) throw Error("gig sweep: the ranks' checks of the points overlap or overrun");
      merged[i] = std::move(s.points[k]);
    }
  std::vector<CheckedPoint> out;
  out.reserve(points);
  for (std::size_t i = 0; i < points; ++i) {
    if (!merged[i]) throw Error("gig sweep: point " + std::to_string(i) + " was checked by no rank");
    out.push_back(std::move(*merged[i]));
  }
  return out;
}

}  // namespace gig::sweep
