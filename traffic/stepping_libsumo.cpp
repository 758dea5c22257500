#include <libsumo/libsumo.h>

#include "traffic/stepping_bench.hpp"
#include "traffic/stepping_measure.inl"

namespace polis {

std::optional<SteppingFigures> measureLibsumo(const SteppingInput& input, std::string& error) {
  return stepping::measure("libsumo", input, error);
}

}  // namespace polis
