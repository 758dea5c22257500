#include <libsumo/libtraci.h>

#include "traffic/stepping_bench.hpp"
#include "traffic/stepping_measure.inl"

namespace polis {

std::optional<SteppingFigures> measureLibtraci(const SteppingInput& input, std::string& error) {
  return stepping::measure("libtraci", input, error);
}

}  // namespace polis
