#pragma once
// The hash the generated GLSL uses too (fgPcg); both sides must produce the same bits.
#include <cstdint>

namespace polis::grammar {

// PCG-RXS-M-XS 32-bit output function on a single state step (Jarkko & Olano 2020).
constexpr uint32_t pcgHash(uint32_t v) {
  const uint32_t s = v * 747796405u + 2891336453u;
  const uint32_t w = ((s >> ((s >> 28u) + 4u)) ^ s) * 277803737u;
  return (w >> 22u) ^ w;
}

// Root cell key of every facade; child keys derive from it (childCellKey).
inline constexpr uint32_t kRootCellKey = 1u;

// Key of the child cell in `slot` of a cell with `key`: a hash of the path of slots.
constexpr uint32_t childCellKey(uint32_t key, uint32_t slot) {
  return pcgHash(key + 0x9E3779B9u * (slot + 1u));
}

// Random number in [0, 1) for a choose node: per building (cell_key 0) or per cell.
// 24 bits so the float is exact on both sides.
constexpr uint32_t chooseHash(uint32_t seed, uint32_t node_id, uint32_t cell_key) {
  return pcgHash(seed ^ pcgHash(node_id ^ pcgHash(cell_key)));
}
inline float chooseUnit(uint32_t hash) { return static_cast<float>(hash >> 8u) * (1.0f / 16777216.0f); }

}  // namespace polis::grammar
