// Running gnuplot (Debian package gnuplot-nox) on a script.
#pragma once

#include <string>

#include "gig/error.h"

namespace gig::plot {

// gnuplot is missing or failed on a script. what() says which and, when it
// is missing, which package provides it.
class PlotError : public Error {
 public:
  using Error::Error;
};

// The gnuplot executable found on PATH (GIG_GNUPLOT, when set, names it
// instead). Throws PlotError naming the Debian package when there is none.
std::string FindGnuplot();

// Runs gnuplot on `script` (a file) with `workdir` as its current folder.
// Throws PlotError with gnuplot's own message when it fails.
void RunGnuplot(const std::string& gnuplot, const std::string& script, const std::string& workdir);

}  // namespace gig::plot
