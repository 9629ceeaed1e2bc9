#include "expected_degree.h"

#include <algorithm>
#include <cmath>

namespace gig::mas::gen {

namespace {

// P(|Δy| ≤ v) for Δy the difference of two uniform points of [0, H].
double WithinOnALine(double v, double h) {
  if (v <= 0) return 0;
  if (v >= h) return 1;
  const double t = 1 - v / h;
  return 1 - t * t;
}

// 20-point Gauss–Legendre on [a, b]: the integrand is smooth on each piece
// (a polynomial in u and √(s² − u²)), so this is exact to rounding.
template <typename F>
double Integrate(F f, double a, double b) {
  static const double x[10] = {0.0765265211334973, 0.2277858511416451, 0.3737060887154195,
                               0.5108670019508271, 0.6360536807265150, 0.7463319064601508,
                               0.8391169718222188, 0.9122344282513259, 0.9639719272779138,
                               0.9931285991850949};
  static const double w[10] = {0.1527533871307258, 0.1491729864726037, 0.1420961093183820,
                               0.1316886384491766, 0.1181945319615184, 0.1019301198172404,
                               0.0832767415767048, 0.0626720483341091, 0.0406014298003869,
                               0.0176140071391521};
  const double mid = (a + b) / 2, half = (b - a) / 2;
  double sum = 0;
  for (int k = 0; k < 10; ++k) sum += w[k] * (f(mid - half * x[k]) + f(mid + half * x[k]));
  return sum * half;
}

}  // namespace

double PlanarWithin(double s, double width, double height) {
  if (s <= 0) return 0;
  if (s * s >= width * width + height * height) return 1;
  auto f = [&](double u) {
    const double v = std::sqrt(std::max(s * s - u * u, 0.0));
    return 2 * (width - u) / (width * width) * WithinOnALine(v, height);
  };
  // The integrand changes form at u = √(s² − H²) (G reaches 1) and u = s
  // (G reaches 0); near u = s the square root is singular in slope, so the
  // last piece is split into shrinking parts.
  const double top = std::min(s, width);
  std::vector<double> cuts{0};
  if (s > height && std::sqrt(s * s - height * height) < top) cuts.push_back(std::sqrt(s * s - height * height));
  double sum = 0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) sum += Integrate(f, cuts[i], cuts[i + 1]);
  double a = cuts.back();
  if (top < s) {
    sum += Integrate(f, a, top);
  } else {
    // Substitute u = s − (s − a)·τ², τ ∈ [0, 1]: the √ singularity becomes smooth.
    const double len = top - a;
    sum += Integrate([&](double tau) { return f(top - len * tau * tau) * 2 * len * tau; }, 0.0, 1.0);
  }
  return std::clamp(sum, 0.0, 1.0);
}

double ExpectedDegree(double radius, const std::vector<LayerPlan>& layers, const Box& box) {
  double total = 0, n = 0;
  for (const LayerPlan& l : layers) {
    n += l.robots;
    double around = (l.robots - 1) * PlanarWithin(radius, box.Width(), box.Height());
    for (const LayerPlan& m : layers) {
      if (&m == &l) continue;
      const double gap = l.altitude - m.altitude;
      if (radius * radius > gap * gap)
        around += m.robots * PlanarWithin(std::sqrt(radius * radius - gap * gap), box.Width(), box.Height());
    }
    total += l.robots * around;
  }
  return total / n;
}

double RadiusForDegree(double k, const std::vector<LayerPlan>& layers, const Box& box) {
  double gap = 0;
  for (const LayerPlan& a : layers)
    for (const LayerPlan& b : layers) gap = std::max(gap, std::abs(a.altitude - b.altitude));
  double low = 0, high = std::sqrt(box.Width() * box.Width() + box.Height() * box.Height() + gap * gap);
  for (int i = 0; i < 200 && high - low > 1e-12 * high; ++i) {
    const double mid = (low + high) / 2;
    (ExpectedDegree(mid, layers, box) < k ? low : high) = mid;
  }
  return (low + high) / 2;
}

}  // namespace gig::mas::gen
