#include "offset_distribution.h"

#include <cmath>

#include "gig/error.h"
#include "gig/mas/model.h"

namespace gig::mas {

namespace {

Eigen::RowVector3d Vector3(const Params& p, const std::string& key) {
  const std::vector<double> v = p.GetNumberList(key);
  if (v.size() != 2 && v.size() != 3)
    throw p.Error(key, "expected [x, y] or [x, y, z], got " + std::to_string(v.size()) + " numbers");
  Eigen::RowVector3d out = Eigen::RowVector3d::Zero();
  for (size_t c = 0; c < v.size(); ++c) out(static_cast<Eigen::Index>(c)) = v[c];
  return out;
}

std::string Text(double v) { return detail::ShortestDouble(v); }

}  // namespace

std::shared_ptr<const Schema> OffsetDistribution::ParamSchema() {
  auto s = std::make_shared<Schema>();
  s->Enum("distribution", {"uniform", "normal"},
          "uniform: each coordinate in [lower, upper]; normal: mean and stddev per coordinate")
      .Default("uniform");
  const std::vector<double> zero{0, 0, 0};
  s->NumberList("lower", "uniform: least offset per coordinate [x, y(, z)]")
      .Default(zero).Min(-kMaxCoordinate).Max(kMaxCoordinate);
  s->NumberList("upper", "uniform: largest offset per coordinate [x, y(, z)]")
      .Default(zero).Min(-kMaxCoordinate).Max(kMaxCoordinate);
  s->NumberList("mean", "normal: mean offset per coordinate")
      .Default(zero).Min(-kMaxCoordinate).Max(kMaxCoordinate);
  s->NumberList("stddev", "normal: standard deviation per coordinate (≥ 0)")
      .Default(zero).Max(kMaxCoordinate);
  s->Int("seed", "seed of the generator (same seed, same offsets)").Default(1).Min(0);
  return s;
}

OffsetDistribution::OffsetDistribution(const Params& p)
    : rng_(static_cast<std::uint64_t>(p.GetInt("seed"))) {
  normal_ = p.GetString("distribution") == "normal";
  const char* lo = normal_ ? "mean" : "lower";
  const char* hi = normal_ ? "stddev" : "upper";
  a_ = Vector3(p, lo);
  b_ = Vector3(p, hi);
  const char* axis = "xyz";
  for (int c = 0; c < 3; ++c) {
    if (!normal_ && a_(c) > b_(c))
      throw p.Error("lower", std::string("lower > upper for coordinate ") + axis[c] + ": " +
                                 Text(a_(c)) + " > " + Text(b_(c)));
    if (normal_ && b_(c) < 0.0)
      throw p.Error("stddev", std::string("expected stddev ≥ 0 for coordinate ") + axis[c] +
                                  ", got " + Text(b_(c)));
  }
}

double OffsetDistribution::Unit() {
  return static_cast<double>(rng_() >> 11) * 0x1.0p-53;
}

Eigen::RowVector3d OffsetDistribution::Draw() {
  Eigen::RowVector3d e;
  for (int c = 0; c < 3; ++c) {
    if (!normal_) {
      e(c) = a_(c) + (b_(c) - a_(c)) * Unit();
    } else {
      const double u1 = 1.0 - Unit();  // (0, 1]
      const double u2 = Unit();
      e(c) = a_(c) + b_(c) * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
    }
  }
  return e;
}

}  // namespace gig::mas
