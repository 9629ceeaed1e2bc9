// Runs lrsnash (Debian lrslib; D. Avis, lrs: exact rational arithmetic) on a
// bimatrix game with integer payoffs and reads the extreme equilibria it
// prints: the independent truth for gig's enumeration. The program is
// started with posix_spawn and an argument vector (no shell), on files in a
// private temporary directory that is removed afterwards.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace gig::finite::testing {

struct LrsEquilibrium {
  Eigen::VectorXd row, column;
};

// The path CMake found (GIG_LRSNASH), or "" when it was not found or is not
// executable.
std::string LrsnashPath();

// Every (x, y) pair lrsnash prints (for each row vertex, the column vertices
// it pairs with). Throws std::runtime_error when lrsnash cannot be run, exits
// non-zero, or prints something this parser does not understand (including
// an equilibrium count that disagrees with the pairs read).
std::vector<LrsEquilibrium> RunLrsnash(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

// "p/q" or "p" as a double (p, q decimal integers, q > 0).
double ParseRational(const std::string& text);

}  // namespace gig::finite::testing
