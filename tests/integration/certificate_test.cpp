// The certificate (gig/certificate.h, `gig verify`, `verify: true`) against
// independent truths: a two-robot game whose deviation gain is computed by
// hand, the Cournot equilibrium and perturbed market points against the
// closed-form best responses derived here from the demand and costs, and
// the MAS operators at the paper's starts (ε ≥ −tolerance, NashConv = Σ ε).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "gig/certificate.h"
#include "gig/engine.h"
#include "gig/result_pair.h"
#include "run_helpers.h"

namespace gig::testing {
namespace GIG_TEST_LOCAL {

using ::testing::HasSubstr;

Composition ComposeText(const std::string& yaml) {
  return Compose(BuiltRegistry(), LoadDocumentString(yaml, "<test>"));
}

Composition ComposeExample(const std::string& relative,
                           const std::vector<std::string>& overrides = {}) {
  Document doc = LoadDocumentFile(ExamplePath(relative));
  for (const auto& o : overrides) ApplyOverride(doc, o);
  return Compose(BuiltRegistry(), doc);
}

std::unique_ptr<State> Restore(const Composition& c, const Json& record) {
  return dynamic_cast<const StateFromRecord&>(*c.game).RestoreState(record, "steps[0]");
}

const Json& PlayerRow(const Json& certificate, const std::string& name) {
  for (const auto& p : certificate["players"])
    if (p["name"] == name) return p;
  throw std::runtime_error("no player " + name);
}

void ExpectNashConvIsTheSum(const Json& c) {
  double sum = 0, most = -1e300;
  for (const auto& p : c["players"]) {
    sum += p["epsilon"].get<double>();
    most = std::max(most, p["epsilon"].get<double>());
  }
  EXPECT_NEAR(c["nash_conv"].get<double>(), sum, 1e-12);
  EXPECT_EQ(c["epsilon"].get<double>(), most);
}

// Two robots 2 apart, one link, each robot its own player (linearized, no
// follower): λ₂ = 2w. A move Δ of robot 1 changes the linearised weight by
// f′(Z)·2Δᵀ(x₁ − x₂), so the best move is d towards the other robot and
// the gain is 2·(−f′(Z))·2·d·r; the true value there is 2 f((r − d)²).
// SDPA: CSDP stops "at the edge of primal feasibility" on this 1×1 LMI.
TEST(Certificate, TwoRobotsGainEqualsTheHandComputedOne) {
  Composition c = ComposeText(R"(
model:
  game: mas-connectivity
  weight: {plugin: exponential-decay, delta: 0.1, c1: 2.0, c2: 6.0}
  layers:
    - {name: g, altitude: 0, min_distance: 0.5, robots: [[0, 0], [2, 0]]}
game:
  concept: nash
  players:
    - {name: A, plugin: mas-operator, controls: [g.1], max_move: 0.2, formulation: linearized}
    - {name: B, plugin: mas-operator, controls: [g.2], max_move: 0.2, formulation: linearized}
solver: {plugin: sdpa}
)");
  const double r = 2.0, d = 0.2, Z = r * r;
  const double rate = std::log(0.1) / (6.0 - 2.0);  // f(Z) = exp(rate (Z − c₁))
  auto f = [&](double z) { return std::exp(rate * (z - 2.0)); };
  const double slope = rate * f(Z);
  const double gain = 2.0 * (-slope) * 2.0 * d * r;

  const Json cert = Certify(c, *c.game->InitialState(), CertificateOptions{});
  ASSERT_TRUE(cert["exact"].get<bool>()) << cert.dump(2);
  for (const char* name : {"A", "B"}) {
    const Json& p = PlayerRow(cert, name);
    EXPECT_NEAR(p["value_now"].get<double>(), 2 * f(Z), 1e-12) << name;
    EXPECT_NEAR(p["epsilon"].get<double>(), gain, 1e-6) << name;
    EXPECT_NEAR(p["value_best"].get<double>(), 2 * f(Z) + gain, 1e-6) << name;
    EXPECT_NEAR(p["true_value_best"].get<double>(), 2 * f((r - d) * (r - d)), 1e-6) << name;
    // The share of its value the move gains: of the value at the deviation, the larger.
    EXPECT_NEAR(p["relative_gain"].get<double>(), gain / (2 * f(Z) + gain), 1e-6) << name;
  }
  EXPECT_NEAR(cert["nash_conv"].get<double>(), 2 * gain, 2e-6);
  ExpectNashConvIsTheSum(cert);
  // A gain of a third of the value is no equilibrium.
  EXPECT_FALSE(cert["certified"].get<bool>());
  EXPECT_THAT(cert["verdict"].get<std::string>(), HasSubstr("not an equilibrium: A gains up to"));
  EXPECT_THAT(cert["verdict"].get<std::string>(), HasSubstr("by a move of at most 0.2"));
}

struct Cournot {
  double a, b;
  std::vector<double> costs;
  // The Cournot equilibrium: P = (a + Σc)/(N + 1), qᵢ = (P − cᵢ)/b.
  std::vector<double> Equilibrium() const {
    double sum = 0;
    for (double c : costs) sum += c;
    const double price = (a + sum) / (costs.size() + 1);
    std::vector<double> q;
    for (double c : costs) q.push_back((price - c) / b);
    return q;
  }
  Composition Compose() const {
    std::vector<std::string> o{"model.a=" + std::to_string(a), "model.b=" + std::to_string(b)};
    for (std::size_t i = 0; i < costs.size(); ++i)
      o.push_back("model.firms[" + std::to_string(i) + "].cost=" + std::to_string(costs[i]));
    return ComposeExample("markets/cournot.yaml", o);
  }
};

Json Quantities(const std::vector<std::string>& names, const std::vector<double>& q) {
  Json j = Json::object();
  for (std::size_t i = 0; i < names.size(); ++i) j[names[i]] = q[i];
  return Json{{"quantities", j}};
}

const std::vector<std::string> kFirms{"F1", "F2", "F3"};

TEST(Certificate, CournotEquilibriumHasEpsilonBelow1e8) {
  for (const Cournot& m : {Cournot{100, 2, {10, 20, 30}}, Cournot{60, 0.5, {5, 7, 9}}}) {
    Composition c = m.Compose();
    const Json cert = Certify(c, *Restore(c, Quantities(kFirms, m.Equilibrium())), CertificateOptions{});
    ASSERT_TRUE(cert["certified"].get<bool>()) << cert.dump(2);
    EXPECT_LE(cert["epsilon"].get<double>(), 1e-8);
    for (const auto& p : cert["players"]) EXPECT_LE(std::abs(p["epsilon"].get<double>()), 1e-8);
    EXPECT_THAT(cert["verdict"].get<std::string>(), HasSubstr("a meta-equilibrium to tolerance"));
  }
}

// A firm alone: profit (a − b(R + q) − cᵢ) q is concave with curvature −b,
// maximised at q* = (a − cᵢ − bR)/(2b), so its gain is b (q* − qᵢ)².
TEST(Certificate, PerturbedCournotPointGainEqualsTheClosedForm) {
  const Cournot m{100, 2, {10, 20, 30}};
  std::vector<double> q = m.Equilibrium();
  q[0] += 1.5;
  q[1] -= 0.7;
  q[2] += 0.2;
  Composition c = m.Compose();
  const Json cert = Certify(c, *Restore(c, Quantities(kFirms, q)), CertificateOptions{});
  ASSERT_TRUE(cert["exact"].get<bool>()) << cert.dump(2);
  double total = 0;
  for (double x : q) total += x;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double rest = total - q[i];
    const double best = (m.a - m.costs[i] - m.b * rest) / (2 * m.b);
    ASSERT_GT(best, 0);
    const Json& p = PlayerRow(cert, kFirms[i]);
    const double gain = m.b * (best - q[i]) * (best - q[i]);
    const double now = (m.a - m.b * total - m.costs[i]) * q[i];
    EXPECT_NEAR(p["epsilon"].get<double>(), gain, 1e-9) << kFirms[i];
    EXPECT_NEAR(p["value_now"].get<double>(), now, 1e-9);
    if (gain > 1e-6 * std::max(1.0, std::abs(now) + gain))
      EXPECT_NEAR(p["relative_gain"].get<double>(), gain / std::max(std::abs(now), std::abs(now + gain)), 1e-9)
          << kFirms[i];
  }
  ExpectNashConvIsTheSum(cert);
  EXPECT_FALSE(cert["certified"].get<bool>());  // F1 gains 4.5 of about 330
}

// A leader L anticipating F: with F's reply (a − c_F − b(R₋ + q))/(2b), L's
// profit ((a + c_F − 2c_L − bR₋ − bq)/2) q has curvature −b/2, maximised at
// q* = (a + c_F − 2c_L − bR₋)/(2b): its gain is (b/2)(q* − q_L)², its value
// now its profit with F's reply to q_L.
TEST(Certificate, PerturbedStackelbergLeaderGainEqualsTheClosedForm) {
  const double a = 20, b = 1, cl = 2, cf = 4;
  Composition c = ComposeExample("markets/stackelberg.yaml");
  const double ql_star = (a + cf - 2 * cl) / (2 * b);
  const double ql = ql_star - 1.25, qf = 3.0;  // F off its reply too
  const Json cert = Certify(c, *Restore(c, Quantities({"L", "F"}, {ql, qf})), CertificateOptions{});
  ASSERT_TRUE(cert["exact"].get<bool>()) << cert.dump(2);
  const Json& leader = PlayerRow(cert, "L");
  const double reply = (a - cf - b * ql) / (2 * b);
  EXPECT_NEAR(leader["value_now"].get<double>(), (a - b * (ql + reply) - cl) * ql, 1e-9);
  EXPECT_NEAR(leader["epsilon"].get<double>(), b / 2 * (ql_star - ql) * (ql_star - ql), 1e-9);
  // F alone: b (q* − q_F)², q* = (a − c_F − b q_L)/(2b).
  const Json& follower = PlayerRow(cert, "F");
  EXPECT_NEAR(follower["epsilon"].get<double>(), b * (reply - qf) * (reply - qf), 1e-9);
  ExpectNashConvIsTheSum(cert);
}

// A best response from scratch is never worse than staying (staying is
// feasible), and every follower reply is enumerated and exact.
TEST(Certificate, MasOperatorsGainAtLeastMinusToleranceAtThePaperStarts) {
  for (const char* example : {"paper/case1.yaml", "paper/case2.yaml"}) {
    SCOPED_TRACE(example);
    Composition c = ComposeExample(example);
    const CertificateOptions options;
    const Json cert = Certify(c, *c.game->InitialState(), options);
    ASSERT_TRUE(cert["exact"].get<bool>()) << cert.dump(2);
    for (const auto& p : cert["players"]) {
      EXPECT_GE(p["epsilon"].get<double>(), -options.tolerance) << p.dump(2);
      EXPECT_TRUE(p["follower"]["enumerated"].get<bool>());
      EXPECT_LE(std::abs(p["follower"]["gap"].get<double>()), 1e-9);
      EXPECT_NEAR(p["value_now"].get<double>(), p["true_value_now"].get<double>(), 1e-12);
    }
    ExpectNashConvIsTheSum(cert);
  }
}

// A heuristic follower that is not enumerated certifies nothing, and a
// solver failure is reported with its status.
TEST(Certificate, NeverCertifiesAHeuristicReplyOrAFailedSolve) {
  {
    Composition c = ComposeExample(
        "paper/case1.yaml", {"game.players[0].anticipates.follower={plugin: jamming-greedy, budget: 1}",
                             "game.players[1].anticipates.follower={plugin: jamming-greedy, budget: 1}"});
    CertificateOptions options;
    options.enumerate_up_to = 0;
    const Json cert = Certify(c, *c.game->InitialState(), options);
    EXPECT_FALSE(cert["certified"].get<bool>());
    EXPECT_THAT(cert["verdict"].get<std::string>(), HasSubstr("not certified"));
    EXPECT_THAT(cert["verdict"].get<std::string>(), HasSubstr("heuristic"));
  }
  {
    Composition c = ComposeExample("paper/case1.yaml", {"solver={plugin: csdp, maxiter: 1}"});
    const Json cert = Certify(c, *c.game->InitialState(), CertificateOptions{});
    EXPECT_FALSE(cert["certified"].get<bool>());
    EXPECT_THAT(cert["verdict"].get<std::string>(), HasSubstr("solve failed: iteration-limit"));
    EXPECT_FALSE(PlayerRow(cert, "P1").contains("epsilon"));
  }
}

Json ReadJson(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return Json::parse(text.str());
}

// Timings differ between two computations of the same certificate.
Json WithoutSeconds(Json j) {
  if (j.is_object()) {
    j.erase("seconds");
    for (auto& [key, value] : j.items()) value = WithoutSeconds(value);
  } else if (j.is_array()) {
    for (auto& value : j) value = WithoutSeconds(value);
  }
  return j;
}

TEST(Certificate, VerifyTrueRecordsWhatGigVerifyComputesFromTheRunJson) {
  const std::string dir = TempDir("certificate-verify");
  const CommandResult run = RunGig("run " + ExamplePath("paper/case1.yaml") + " -q -o " + dir +
                                   " --set verify=true --set game.schedule.max_steps=8");
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("verdict: "));
  const Json recorded = ReadJson(dir + "/run.json");
  EXPECT_EQ(recorded["format_version"], gig::kRunFormatVersion);
  ASSERT_TRUE(recorded.contains("certificate"));
  EXPECT_TRUE(recorded["certificate"]["epsilon"].is_number());

  // After 8 steps case 1 is not at rest: computed exactly, not an equilibrium.
  const CommandResult verify = RunGig("verify " + dir + "/run.json -o " + dir + "/cert.json");
  ASSERT_EQ(verify.status, 5) << verify.output;
  EXPECT_THAT(verify.output, HasSubstr("NashConv"));
  const Json computed = ReadJson(dir + "/cert.json");
  EXPECT_EQ(WithoutSeconds(computed), WithoutSeconds(recorded["certificate"]));
  std::filesystem::remove_all(dir);
}

TEST(Certificate, BadRunJsonIsExit2WithTheKeyPath) {
  const std::string dir = TempDir("certificate-bad");
  ASSERT_EQ(RunGig("run " + ExamplePath("paper/case1.yaml") + " -q -o " + dir +
                   " --set game.schedule.max_steps=2").status,
            0);
  Json run = ReadJson(dir + "/run.json");
  run["steps"][2]["positions"][0][2] = 5.0;  // uav.1 off its layer's altitude
  {
    std::ofstream out(dir + "/bad.json");
    out << run.dump();
  }
  CommandResult r = RunGig("verify " + dir + "/bad.json -o " + dir + "/c.json");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("steps[2].positions[0][2]: expected the altitude"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/c.json"));

  {
    std::ofstream out(dir + "/cut.json");
    out << run.dump().substr(0, 100);
  }
  r = RunGig("verify " + dir + "/cut.json");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("cut.json"));
  r = RunGig("verify " + dir + "/missing.json");
  EXPECT_EQ(r.status, 2) << r.output;
  std::filesystem::remove_all(dir);
}

// A format-3 result (before the certificate) is still read.
TEST(Certificate, GigVerifyReadsAFormat3Result) {
  const std::string dir = TempDir("certificate-v3");
  ASSERT_EQ(RunGig("run " + ExamplePath("markets/cournot.yaml") + " -q -o " + dir).status, 0);
  Json run = ReadJson(dir + "/run.json");
  run["format_version"] = 3;
  {
    std::ofstream out(dir + "/v3.json");
    out << run.dump();
  }
  const CommandResult r = RunGig("verify " + dir + "/v3.json");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("a meta-equilibrium to tolerance"));
  std::filesystem::remove_all(dir);
}

// ---- the verdict: a threshold on each player's gain, relative to its value ----

// The relative gain of each player, from the certificate's own values: the
// most any move gains (the program's optimum bounds every deviation) over
// the values' magnitude.
void ExpectRelativeGainsFromTheValues(const Json& c) {
  for (const auto& p : c["players"]) {
    const double now = p["value_now"].get<double>(), best = p["value_best"].get<double>();
    const double optimum = p["response"]["value"].get<double>();
    const double gain = std::max(best, optimum) - now;
    const double scale = std::max({std::abs(now), std::abs(best), std::abs(optimum)});
    EXPECT_NEAR(p["gain_bound"].get<double>(), gain, 1e-15 * scale) << p["name"];
    if (gain > 1e-6 * std::max(1.0, scale))
      EXPECT_NEAR(p["relative_gain"].get<double>(), gain / scale, 1e-12) << p["name"];
  }
}

TEST(CertificateVerdict, AFirstStepOfCase1IsExit5NamingWhoGainsAndHowMuch) {
  const std::string dir = TempDir("verdict-first-step");
  ASSERT_EQ(RunGig("run " + ExamplePath("paper/case1.yaml") + " -q -o " + dir +
                   " --set game.schedule.max_steps=1").status,
            0);
  const CommandResult r = RunGig("verify " + dir + "/run.json");
  EXPECT_EQ(r.status, 5) << r.output;
  EXPECT_THAT(r.output, HasSubstr("verdict: not an equilibrium: "));
  EXPECT_THAT(r.output, HasSubstr("by a move of at most 0.2"));
  const Json c = ReadJson(dir + "/certificate.json");
  EXPECT_TRUE(c["exact"].get<bool>());
  EXPECT_FALSE(c["certified"].get<bool>());
  ExpectRelativeGainsFromTheValues(c);
  // Independently of the linearised program: with exact weights and the
  // exact worst cut, the deviation found gains more than 0.1 % of the value.
  double most = 0;
  for (const auto& p : c["players"])
    most = std::max(most, p["true_gain"].get<double>() / p["true_value_now"].get<double>());
  EXPECT_GT(most, 1e-3);
  EXPECT_GT(c["relative_epsilon"].get<double>(), 1e-3);
  // A threshold above the largest relative gain accepts it.
  const CommandResult loose = RunGig("verify " + dir + "/run.json --epsilon 0.5 -o " + dir + "/loose.json");
  EXPECT_EQ(loose.status, 0) << loose.output;
  EXPECT_THAT(loose.output, HasSubstr("an ε-meta-equilibrium"));
  std::filesystem::remove_all(dir);
}

TEST(CertificateVerdict, ConvergedRunsAreExit0) {
  const std::string dir = TempDir("verdict-converged");
  for (const std::string example : {"markets/cournot.yaml", "paper/case2.yaml"}) {
    const std::string out = dir + "/" + std::filesystem::path(example).stem().string();
    ASSERT_EQ(RunGig("run " + ExamplePath(example) + " -q -o " + out).status, 0) << example;
    const CommandResult r = RunGig("verify " + out + "/run.json");
    EXPECT_EQ(r.status, 0) << example << ": " << r.output;
    const Json c = ReadJson(out + "/certificate.json");
    EXPECT_TRUE(c["certified"].get<bool>()) << example;
    EXPECT_LE(c["relative_epsilon"].get<double>(), 1e-3) << example;
    ExpectRelativeGainsFromTheValues(c);
  }
  std::filesystem::remove_all(dir);
}

// The Cournot closed form: after one step firm i's gain is b(qᵢ* − qᵢ)²
// (perturbed points above); its share of the firm's value is unit-free, so
// scaling every price by 1000 changes no verdict.
TEST(CertificateVerdict, TheVerdictDoesNotDependOnThePayoffsUnit) {
  const std::string dir = TempDir("verdict-scale");
  Json shares[2];
  for (int k = 0; k < 2; ++k) {
    const std::string out = dir + "/" + std::to_string(k);
    std::string args = "run " + ExamplePath("markets/cournot.yaml") + " -q -o " + out +
                       " --set game.schedule.max_steps=1";
    if (k == 1) {
      const Json config = ReadJson(dir + "/0/run.json")["config"];
      args += " --set model.a=" + std::to_string(1000 * config["model"]["a"].get<double>()) +
              " --set model.b=" + std::to_string(1000 * config["model"]["b"].get<double>());
      for (std::size_t i = 0; i < config["model"]["firms"].size(); ++i)
        args += " --set model.firms[" + std::to_string(i) +
                "].cost=" + std::to_string(1000 * config["model"]["firms"][i]["cost"].get<double>());
    }
    ASSERT_EQ(RunGig(args).status, 0) << args;
    const CommandResult r = RunGig("verify " + out + "/run.json");
    EXPECT_EQ(r.status, 5) << r.output;
    shares[k] = ReadJson(out + "/certificate.json")["relative_epsilon"];
  }
  EXPECT_GT(shares[0].get<double>(), 1e-3);
  EXPECT_NEAR(shares[1].get<double>(), shares[0].get<double>(), 1e-6 * shares[0].get<double>());
  std::filesystem::remove_all(dir);
}

TEST(CertificateVerdict, ABadEpsilonIsExit2BeforeAnythingIsComputed) {
  const std::string dir = TempDir("verdict-bad-epsilon");
  ASSERT_EQ(RunGig("run " + ExamplePath("paper/case1.yaml") + " -q -o " + dir +
                   " --set game.schedule.max_steps=1").status,
            0);
  for (const std::string bad : {"-1", "nan", "inf", "abc", "1e-3x", "''"}) {
    const CommandResult r = RunGig("verify " + dir + "/run.json --epsilon " + bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr("--epsilon: expected a finite number >= 0")) << bad;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/certificate.json"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gig::testing
