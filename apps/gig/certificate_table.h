// The certificate (run.json's `certificate`, gig/certificate.h) as a table
// for the terminal: one row per player, then NashConv and the verdict.
#pragma once

#include <ostream>

#include "gig/game.h"

namespace gig::app {

void PrintCertificate(const Json& certificate, std::ostream& out);

}  // namespace gig::app
