#pragma once
// PNG output with attribution: a legible credit stamped into a corner and PNG metadata.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace polis {

inline constexpr const char* kOsmAttribution = "\xC2\xA9 OpenStreetMap contributors";

// Stamps `text` (ASCII, plus a leading U+00A9 drawn as a circled c) into the bottom-right
// corner of an RGBA8 image on a light backing box. Scales with the image height.
void stampAttribution(std::vector<uint8_t>& rgba, uint32_t width, uint32_t height,
                      const std::string& text);

// Writes RGBA8 (top row first) as PNG with Copyright/Software metadata. Returns false and
// fills `error` when the file cannot be written.
bool writePng(const std::filesystem::path& file, const std::vector<uint8_t>& rgba, uint32_t width,
              uint32_t height, const std::string& copyright, std::string& error);

}  // namespace polis
