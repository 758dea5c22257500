// polis-traci-probe: the stepping benchmark over TraCI's socket (libtraci), in a process of its
// own. Loaded beside libsumo in one process, libtraci's calls do not go through the socket, so
// measureLibtraci() runs this instead.
// usage: polis-traci-probe NET TRIPS BEGIN_S WARM_UP_S STEPS STEP_S SEED
// prints: api vehicles warm_up_wall_s step_ms readback_ms vehicle_updates_per_s
#include <cstdio>
#include <cstdlib>

#include <libsumo/libtraci.h>

#include "traffic/stepping_bench.hpp"
#include "traffic/stepping_measure.inl"

int main(int argc, char** argv) {
  if (argc != 8) {
    std::fprintf(stderr, "usage: polis-traci-probe NET TRIPS BEGIN_S WARM_UP_S STEPS STEP_S SEED\n");
    return 2;
  }
  polis::SteppingInput input{argv[1], argv[2], std::atof(argv[3]), std::atof(argv[4]), std::atoi(argv[5]),
                             std::atof(argv[6]), unsigned(std::atol(argv[7]))};
  std::string error;
  const auto f = polis::stepping::measure("libtraci", input, error);
  if (!f) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  std::printf("%s %.6f %.6f %.6f %.6f %.6f\n", f->api.c_str(), f->vehicles_mean, f->warm_up_wall_s,
              f->step_ms_median, f->readback_ms_median, f->vehicle_updates_per_s);
  return 0;
}
