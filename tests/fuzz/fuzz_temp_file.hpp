#pragma once
// The importers read files, so file-level fuzz targets write each input to one temporary file.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

// One file per extension (readers pick their parser by it), reused across runs.
inline std::filesystem::path fuzzInputFile(const uint8_t* data, size_t size, const char* ext) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("polis-fuzz-" + std::to_string(getpid()) + ext);
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(data),
                                              static_cast<std::streamsize>(size));
  return file;
}
