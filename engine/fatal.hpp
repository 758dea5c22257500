#pragma once
// The engine's error policy outside Vulkan calls: the frame loop never throws, so broken
// preconditions print their location and abort, in Release builds too (CI runs Release).
// No Vulkan here, so CPU-only parts (the offset allocator) stay testable without a device.

namespace polis {

// Prints "file:line: fatal: message" to stderr and aborts.
[[noreturn]] void engineFatal(const char* file, int line, const char* message);

}  // namespace polis

#define ENGINE_FATAL(message) ::polis::engineFatal(__FILE__, __LINE__, message)

// Precondition check that stays on under NDEBUG, unlike assert.
#define ENGINE_REQUIRE(condition, message)                               \
  do {                                                                   \
    if (!(condition)) ::polis::engineFatal(__FILE__, __LINE__, message); \
  } while (0)
