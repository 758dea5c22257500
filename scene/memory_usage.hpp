#pragma once
// Host memory of this process, for stage reports: resident set now (/proc/self/statm) and its
// peak so far (getrusage ru_maxrss).
#include <cstdint>
#include <string>
#include <vector>

namespace polis {

struct RssSample {
  std::string stage;      // the stage that just ended
  uint64_t current_bytes = 0;
  uint64_t peak_bytes = 0;
};

// 0 where the system does not say.
uint64_t currentRssBytes();
uint64_t peakRssBytes();
RssSample sampleRss(std::string stage);

}  // namespace polis
