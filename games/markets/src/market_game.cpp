#include "gig/markets/market_game.h"

#include <set>

#include "gig/error.h"

namespace gig::markets {

namespace {
const MarketState& AsMarket(const State& state) { return AsMarketState(state, "market"); }
std::string Text(double v) { return detail::ShortestDouble(v); }
}  // namespace

std::unique_ptr<State> MarketGame::InitialState() const {
  std::lock_guard<std::mutex> lock(notes_mutex_);
  for (std::size_t i = 0; i < controllers_.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (controllers_[i].firm == controllers_[j].firm)
        throw ConfigError(controllers_[i].at.path(),
                          "firm '" + model_.firms[controllers_[i].firm].name +
                              "' is already controlled by the player at " +
                              controllers_[j].section,
                          controllers_[i].at.line(), controllers_[i].at.file());
  for (const Note& f : followers_) {
    const Note* controller = nullptr;
    for (const Note& c : controllers_)
      if (c.firm == f.firm) controller = &c;
    const std::string& name = model_.firms[f.firm].name;
    if (controller == nullptr)
      throw ConfigError(f.at.path(),
                        "firm '" + name +
                            "' is anticipated as a follower but no player controls it, so its "
                            "reaction would never be played (add a player {plugin: market-firm, "
                            "firm: " + name + "})",
                        f.at.line(), f.at.file());
    if (f.section.rfind(controller->section + ".", 0) == 0)
      throw ConfigError(f.at.path(),
                        "firm '" + name + "' cannot be its own follower: a leader anticipates "
                        "another firm",
                        f.at.line(), f.at.file());
  }
  if (regulators_.size() > 1)
    throw ConfigError(regulators_[1].at.path(),
                      "the market has one tax, already set by the regulator at " +
                          regulators_[0].section,
                      regulators_[1].at.line(), regulators_[1].at.file());
  std::vector<double> q;
  for (const Firm& f : model_.firms) q.push_back(f.quantity);
  const double tax = regulators_.empty() ? 0.0 : regulators_[0].start;
  return std::make_unique<MarketState>(std::move(q), tax);
}

void MarketGame::NoteController(int firm, const Params& where, const std::string& key) const {
  std::lock_guard<std::mutex> lock(notes_mutex_);
  controllers_.push_back({firm, where.Error(key, ""), where.path()});
}

void MarketGame::NoteFollower(int firm, const Params& where, const std::string& key) const {
  std::lock_guard<std::mutex> lock(notes_mutex_);
  followers_.push_back({firm, where.Error(key, ""), where.path()});
}

void MarketGame::NoteRegulator(double min, double max, double start, const Params& where) const {
  std::lock_guard<std::mutex> lock(notes_mutex_);
  regulators_.push_back({min, max, start, where.Error("tax", ""), where.path()});
  taxed_ = true;
}

Json MarketGame::Describe(const State& state) const {
  const MarketState& s = AsMarket(state);
  const double price = model_.Price(s.Total());
  Json quantities = Json::object(), profits = Json::object();
  for (std::size_t i = 0; i < model_.firms.size(); ++i) {
    quantities[model_.firms[i].name] = s.quantities()[i];
    profits[model_.firms[i].name] = (price - UnitCost(model_, s, static_cast<int>(i))) *
                                    s.quantities()[i];
  }
  Json d{{"price", price},
         {"total_quantity", s.Total()},
         {"quantities", quantities},
         {"profits", profits}};
  if (Taxed()) {  // only then: untaxed runs record what they always did
    d["tax"] = s.tax();
    d["welfare"] = Welfare(model_, s);
  }
  return d;
}

Json MarketGame::DescribeModel() const {
  Json firms = Json::array();
  for (const Firm& f : model_.firms) firms.push_back(Json{{"name", f.name}, {"cost", f.cost}});
  return Json{{"demand", Json{{"a", model_.a}, {"b", model_.b}}}, {"firms", firms}};
}

std::vector<std::pair<std::string, double>> MarketGame::Columns(const State& state) const {
  const MarketState& s = AsMarket(state);
  const double price = model_.Price(s.Total());
  std::vector<std::pair<std::string, double>> columns;
  for (std::size_t i = 0; i < model_.firms.size(); ++i) {
    columns.emplace_back(model_.firms[i].name + ".q", s.quantities()[i]);
    columns.emplace_back(model_.firms[i].name + ".profit",
                         (price - UnitCost(model_, s, static_cast<int>(i))) * s.quantities()[i]);
  }
  if (Taxed()) {
    columns.emplace_back("tax", s.tax());
    columns.emplace_back("welfare", Welfare(model_, s));
  }
  return columns;
}

std::unique_ptr<State> MarketGame::RestoreState(const Json& record, const std::string& path) const {
  const std::string where = path + ".quantities";
  if (!record.is_object() || !record.contains("quantities") || !record["quantities"].is_object())
    throw ConfigError(where, "expected the firms' quantities, {firm: quantity, ...}");
  const Json& given = record["quantities"];
  std::vector<double> q;
  for (const Firm& f : model_.firms) {
    if (!given.contains(f.name)) throw ConfigError(where + "." + f.name, "missing");
    const Json& v = given[f.name];
    // A quantity beyond a/b already drives the price below 0.
    if (!v.is_number() || !(v.get<double>() >= 0.0) || v.get<double>() > 1e12)
      throw ConfigError(where + "." + f.name, "expected a quantity in [0, 1e12]");
    q.push_back(v.get<double>());
  }
  if (given.size() != model_.firms.size())
    throw ConfigError(where, "expected exactly the model's " + std::to_string(model_.firms.size()) +
                                 " firms");
  double tax = 0.0;
  if (Taxed()) {
    std::lock_guard<std::mutex> lock(notes_mutex_);
    const RegulatorNote& r = regulators_.front();
    if (!record.contains("tax") || !record["tax"].is_number() ||
        !(record["tax"].get<double>() >= r.min && record["tax"].get<double>() <= r.max))
      throw ConfigError(path + ".tax", "expected the tax, a number in the regulator's [" +
                                           Text(r.min) + ", " + Text(r.max) + "]");
    tax = record["tax"].get<double>();
  }
  return std::make_unique<MarketState>(std::move(q), tax);
}

double MarketGame::Value(const State& state) const {
  return model_.Price(AsMarket(state).Total());
}

Schema MarketGameSchema() {
  auto firm = std::make_shared<Schema>();
  firm->String("name", "the firm's name (players and followers refer to it)").Required().AsName();
  firm->Double("cost", "cᵢ: constant marginal cost (< a)").Required().Min(0.0);
  firm->Double("quantity", "initial quantity").Default(0.0).Min(0.0);
  Schema s;
  s.Double("a", "a: inverse demand intercept, P = a − bQ").Required().Min(0.0, true);
  s.Double("b", "b: inverse demand slope, P = a − bQ").Default(1.0).Min(0.0, true);
  s.ListOf("firms", firm, "the firms of the market").Required();
  return s;
}

std::unique_ptr<PluginObject> CreateMarketGame(const CreateContext& ctx) {
  const Params& p = ctx.params;
  MarketModel m;
  m.a = p.GetDouble("a");
  m.b = p.GetDouble("b");
  const std::vector<Params> firms = p.Children("firms");
  if (firms.empty()) throw p.Error("firms", "expected at least one firm");
  std::set<std::string> names;
  for (const Params& f : firms) {
    Firm firm{f.GetString("name"), f.GetDouble("cost"), f.GetDouble("quantity")};
    if (firm.name.empty()) throw f.Error("name", "expected a non-empty name");
    if (!names.insert(firm.name).second)
      throw f.Error("name", "two firms are named '" + firm.name + "'");
    if (!(firm.cost < m.a))
      throw f.Error("cost", "firm '" + firm.name + "' has marginal cost " + Text(firm.cost) +
                                " ≥ the demand intercept a = " + Text(m.a) +
                                ": it has no positive output at any price the market can reach");
    m.firms.push_back(firm);
  }
  return std::make_unique<MarketGame>(std::move(m));
}

const MarketGame& RequireMarket(const CreateContext& ctx) {
  const auto* g = dynamic_cast<const MarketGame*>(ctx.game.get());
  if (g == nullptr)
    throw ConfigError(ctx.params.path(), "this plugin plays the market game (model: {game: market})",
                      LineOf(ctx.params.node()), ctx.params.source().file);
  return *g;
}

}  // namespace gig::markets
