#include "scene/memory_usage.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>

namespace polis {

uint64_t currentRssBytes() {
  std::FILE* file = std::fopen("/proc/self/statm", "r");
  if (!file) return 0;
  unsigned long long size = 0, resident = 0;
  const int read = std::fscanf(file, "%llu %llu", &size, &resident);
  std::fclose(file);
  if (read != 2) return 0;
  return resident * static_cast<uint64_t>(sysconf(_SC_PAGESIZE));
}

uint64_t peakRssBytes() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0;
  return static_cast<uint64_t>(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

RssSample sampleRss(std::string stage) {
  return {std::move(stage), currentRssBytes(), peakRssBytes()};
}

}  // namespace polis
