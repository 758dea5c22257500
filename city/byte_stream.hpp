#pragma once
// Little-endian byte streams for the baked tile files (city/tile_file.hpp). The writer appends
// to a vector; the reader never reads past its span: the first overrun sets failed() and every
// later read returns zeros, so a truncated or corrupt payload is reported once, by the caller,
// instead of crashing.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace polis {

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<uint8_t>& out) : m_out(out) {}
  void u8(uint8_t v) { m_out.push_back(v); }
  void u16(uint16_t v) { put(v, 2); }
  void u32(uint32_t v) { put(v, 4); }
  void u64(uint64_t v) { put(v, 8); }
  void i32(int32_t v) { u32(static_cast<uint32_t>(v)); }
  void i64(int64_t v) { u64(static_cast<uint64_t>(v)); }
  void f32(float v) { u32(std::bit_cast<uint32_t>(v)); }
  void f64(double v) { u64(std::bit_cast<uint64_t>(v)); }
  void vec2(glm::vec2 v) { f32(v.x), f32(v.y); }
  void vec3(glm::vec3 v) { f32(v.x), f32(v.y), f32(v.z); }
  void dvec2(glm::dvec2 v) { f64(v.x), f64(v.y); }
  void dvec3(glm::dvec3 v) { f64(v.x), f64(v.y), f64(v.z); }
  std::size_t size() const { return m_out.size(); }

 private:
  // Byte by byte from the low end, so the file is little-endian on any host.
  void put(uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) m_out.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
  std::vector<uint8_t>& m_out;
};

class ByteReader {
 public:
  explicit ByteReader(std::span<const uint8_t> in) : m_in(in) {}
  uint8_t u8() { return static_cast<uint8_t>(get(1)); }
  uint16_t u16() { return static_cast<uint16_t>(get(2)); }
  uint32_t u32() { return static_cast<uint32_t>(get(4)); }
  uint64_t u64() { return get(8); }
  int32_t i32() { return static_cast<int32_t>(u32()); }
  int64_t i64() { return static_cast<int64_t>(u64()); }
  float f32() { return std::bit_cast<float>(u32()); }
  double f64() { return std::bit_cast<double>(u64()); }
  glm::vec2 vec2() { const float x = f32(); return {x, f32()}; }
  glm::vec3 vec3() {
    const float x = f32(), y = f32();
    return {x, y, f32()};
  }
  glm::dvec2 dvec2() { const double x = f64(); return {x, f64()}; }
  glm::dvec3 dvec3() {
    const double x = f64(), y = f64();
    return {x, y, f64()};
  }
  // Whether `count` items of `item_bytes` each can still be read; false also marks failure, so
  // a corrupt count never leads to a huge allocation.
  bool canRead(uint64_t count, uint64_t item_bytes) {
    if (m_failed || item_bytes == 0 || count > remaining() / item_bytes) m_failed = true;
    return !m_failed;
  }
  std::size_t remaining() const { return m_failed ? 0 : m_in.size() - m_pos; }
  std::size_t position() const { return m_pos; }
  bool failed() const { return m_failed; }

 private:
  uint64_t get(int bytes) {
    if (m_failed || m_in.size() - m_pos < static_cast<std::size_t>(bytes)) {
      m_failed = true;
      return 0;
    }
    uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= static_cast<uint64_t>(m_in[m_pos + i]) << (8 * i);
    m_pos += static_cast<std::size_t>(bytes);
    return v;
  }
  std::span<const uint8_t> m_in;
  std::size_t m_pos = 0;
  bool m_failed = false;
};

}  // namespace polis
