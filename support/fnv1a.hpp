#pragma once
// FNV-1a over bytes: cache keys (compiled shaders, SUMO networks, demand, live answers), not a
// defence against forgery.
#include <cstdint>
#include <string_view>

namespace polis {

constexpr uint64_t fnv1a(std::string_view bytes, uint64_t hash = 14695981039346656037ull) {
  for (unsigned char c : bytes) hash = (hash ^ c) * 1099511628211ull;
  return hash;
}

}  // namespace polis
