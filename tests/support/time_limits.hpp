#pragma once
// Time limits in tests scale with the build: the sanitizer build (ASan + UBSan at -O1, preset
// "sanitize") runs the same code 2-4x slower, and the scaled limits still catch a complexity
// regression there.
namespace polis::test {
#ifdef POLIS_SANITIZED
inline constexpr double kTimeScale = 4.0;
#else
inline constexpr double kTimeScale = 1.0;
#endif
}  // namespace polis::test
