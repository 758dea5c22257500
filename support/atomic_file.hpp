#pragma once
// Files other runs read back (baked tiles and manifests, caches) and outputs users keep
// (images, reports, exports) are written under a temporary name beside the target, flushed to
// the disk and renamed over it. A full disk, a file size limit, an unwritable folder or a
// killed process then leaves the previous file or none, never half a new one that a later run
// would take as valid.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

namespace polis {

// Writes `bytes` as `file`, creating its folder. Returns an empty string, or what went wrong
// naming the file and the system's reason ("out/a.png: No space left on device").
std::string writeFileAtomically(const std::filesystem::path& file, std::span<const uint8_t> bytes);
std::string writeFileAtomically(const std::filesystem::path& file, std::string_view text);

// For writers that need a path of their own (an image library): write to temporaryPathFor(file)
// (same folder, same extension, unique per process and call), then commitFile() it. On failure
// the temporary is removed; discardFile() removes it when the writer itself failed.
std::filesystem::path temporaryPathFor(const std::filesystem::path& file);
std::string commitFile(const std::filesystem::path& temporary, const std::filesystem::path& file);
void discardFile(const std::filesystem::path& temporary);

}  // namespace polis
