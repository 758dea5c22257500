#pragma once
// Golden-image comparison for image tests (OpenImageIO). With POLIS_UPDATE_GOLDENS=1 the
// render replaces the golden instead (scripts/update-goldens.sh); otherwise a mismatch writes
// the actual image and a diff next to the build for inspection.
#include <cstdint>
#include <string>
#include <vector>

namespace polis::test {

struct GoldenResult {
  bool ok = false;
  std::string message;
};

// Pixels differing by more than 10% in any channel may be at most `max_bad_fraction` of the
// image, and the mean absolute error at most `max_mean_error` (0..1).
GoldenResult compareWithGolden(const std::string& name, const std::vector<uint8_t>& rgba,
                               uint32_t width, uint32_t height, double max_bad_fraction = 0.003,
                               double max_mean_error = 0.004);

}  // namespace polis::test
