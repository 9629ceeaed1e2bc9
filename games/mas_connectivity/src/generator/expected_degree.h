// The disk radius of `links: degree:K`: the R at which a robot has K
// neighbours within R (3-D distance) on average, when every robot is placed
// independently and uniformly in the box at its layer's altitude
// (docs/config.md, "Generated configs"):
//   E[degree](R) = (1/n) Σ_l n_l [ (n_l − 1) F(R) + Σ_{m≠l} n_m F(√(R² − (a_l − a_m)²)) ],
// F(s) = P(‖u − v‖ ≤ s) for u, v independent and uniform in the W × H box,
// F(s) = 0 for R below the altitude gap. E[degree] rises from 0 to n − 1,
// so R is found by bisection.
#pragma once

#include <vector>

#include "placement.h"

namespace gig::mas::gen {

// F(s): the planar distance of two independent uniform points of a W × H
// box is at most s. Exact up to quadrature: ∫₀^W 2(W − u)/W² · G(√(s² − u²)) du
// with G(v) = P(|Δy| ≤ v) = 1 − (1 − v/H)² (v ≤ H), by Gauss–Legendre on
// pieces split where the integrand's form changes.
double PlanarWithin(double s, double width, double height);

// The mean number of robots within `radius` of a robot (formula above).
double ExpectedDegree(double radius, const std::vector<LayerPlan>& layers, const Box& box);

// The radius with ExpectedDegree = k (0 < k < n − 1), to a relative 1e-12.
double RadiusForDegree(double k, const std::vector<LayerPlan>& layers, const Box& box);

}  // namespace gig::mas::gen
