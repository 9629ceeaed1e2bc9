// gig_scale_config ROBOTS LAYERS complete|disk PSI all|one [DENSITY] [SEED] [SOLVER]: prints the
// seeded scaled instance of scale_instances.h as a config for `gig run` (to
// time and measure whole runs, e.g. with /usr/bin/time -v, on any build).
#include <cctype>
#include <cstdlib>
#include <iostream>
#include <string>

#include "scale_instances.h"

int main(int argc, char** argv) {
  if (argc < 6) {
    std::cerr << "usage: gig_scale_config ROBOTS LAYERS complete|disk PSI all|one [DENSITY] [SEED] [SOLVER]\n";
    return 2;
  }
  gig::bench::ScaleInstance in;
  in.robots = std::atoi(argv[1]);
  in.layers = std::atoi(argv[2]);
  in.disk = std::string(argv[3]) == "disk";
  in.budget = std::atoi(argv[4]);
  in.players_all = std::string(argv[5]) == "all";
  if (argc > 6) in.disk_density = std::atof(argv[6]);
  if (argc > 7) in.seed = static_cast<unsigned>(std::atoi(argv[7]));
  if (argc > 8) in.solver = argv[8];
  for (char ch : in.solver)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_')) {
      std::cerr << "gig_scale_config: SOLVER must be a plugin name (letters, digits, - and _)\n";
      return 2;
    }
  if (in.robots < in.layers || in.layers < 1 || in.layers > 10 || in.budget < 1 || !(in.disk_density > 0.0)) {
    std::cerr << "gig_scale_config: need 1 ≤ LAYERS ≤ 10, ROBOTS ≥ LAYERS, PSI ≥ 1, DENSITY > 0\n";
    return 2;
  }
  int links = 0;
  const std::string config = gig::bench::ScaleConfig(in, &links);
  std::cout << "# " << in.robots << " robots, " << in.layers << " layers, " << links << " links\n" << config;
  return 0;
}
