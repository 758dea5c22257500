#include "support/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

namespace polis {
namespace fs = std::filesystem;
namespace {

std::string failure(const fs::path& file, const char* what, int error) {
  return file.string() + ": " + what + ": " + std::strerror(error);
}

// fsync of the folder makes the rename itself durable.
void syncFolder(const fs::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

std::string createFolder(const fs::path& file) {
  if (!file.has_parent_path()) return {};
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  if (ec) return file.string() + ": cannot create its folder: " + ec.message();
  return {};
}

}  // namespace

fs::path temporaryPathFor(const fs::path& file) {
  static std::atomic<uint64_t> counter{0};
  // A dot name: listings and globs of the folder skip it; the extension stays last so writers
  // that pick a format by it still do.
  const std::string name = "." + file.stem().string() + ".partial-" + std::to_string(::getpid()) +
                           "-" + std::to_string(counter++) + file.extension().string();
  return file.parent_path() / name;
}

void discardFile(const fs::path& temporary) {
  std::error_code ec;
  fs::remove(temporary, ec);
}

std::string commitFile(const fs::path& temporary, const fs::path& file) {
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    discardFile(temporary);
    return failure(file, "cannot reopen what was written", error);
  }
  const bool synced = ::fsync(fd) == 0;
  const int sync_error = errno;
  const bool closed = ::close(fd) == 0;
  const int close_error = errno;
  if (!synced || !closed) {
    discardFile(temporary);
    return failure(file, "cannot flush to disk", synced ? close_error : sync_error);
  }
  if (::rename(temporary.c_str(), file.c_str()) != 0) {
    const int error = errno;
    discardFile(temporary);
    return failure(file, "cannot rename into place", error);
  }
  syncFolder(file.parent_path());
  return {};
}

std::string writeFileAtomically(const fs::path& file, std::span<const uint8_t> bytes) {
  if (std::string error = createFolder(file); !error.empty()) return error;
  const fs::path temporary = temporaryPathFor(file);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return failure(file, "cannot create", errno);
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      // A short write without an error is a full disk or a size limit reached.
      const int error = n < 0 ? errno : ENOSPC;
      ::close(fd);
      discardFile(temporary);
      return failure(file, "cannot write", error);
    }
    written += std::size_t(n);
  }
  if (::close(fd) != 0) {
    const int error = errno;
    discardFile(temporary);
    return failure(file, "cannot write", error);
  }
  return commitFile(temporary, file);
}

std::string writeFileAtomically(const fs::path& file, std::string_view text) {
  return writeFileAtomically(
      file, std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

}  // namespace polis
