// Lets one header declare structs and constants for both C++ and GLSL.
// In C++ the GLSL names map onto glm types inside namespace polis::gpu; in GLSL they are native.
#ifndef POLIS_SHARED_TYPES_H
#define POLIS_SHARED_TYPES_H

#ifdef __cplusplus
#include <cstdint>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace polis::gpu {
using uint = uint32_t;
using uvec4 = glm::uvec4;
using vec4 = glm::vec4;
using mat4 = glm::mat4;
}  // namespace polis::gpu

#define POLIS_GPU_BEGIN namespace polis::gpu {
#define POLIS_GPU_END }
#define POLIS_CONSTANT(type, name, value) inline constexpr type name = value;
#else
#define POLIS_GPU_BEGIN
#define POLIS_GPU_END
#define POLIS_CONSTANT(type, name, value) const type name = value;
#endif

#endif
