// The finite family draws its generated games with gig's seeded random
// numbers (gig/seeded_random.h: the same on every machine).
#pragma once

#include "gig/seeded_random.h"

namespace gig::finite {

using gig::RequireFullWords;
using gig::SeededEngine;
using gig::UniformInt;
using gig::UniformReal;
using gig::UniformUnit;

}  // namespace gig::finite
