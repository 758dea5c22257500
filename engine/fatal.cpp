#include "engine/fatal.hpp"

#include <cstdio>
#include <cstdlib>

namespace polis {

void engineFatal(const char* file, int line, const char* message) {
  std::fprintf(stderr, "%s:%d: fatal: %s\n", file, line, message);
  std::fflush(stderr);
  std::abort();
}

}  // namespace polis
