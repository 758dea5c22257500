#pragma once
// Counted warnings shared by importers and city generation. Bad input never aborts an import:
// each problem becomes one Diagnostic naming the source (file, element id or line:column) and
// is counted by kind so summaries and `--strict` can act on it.
#include <cstddef>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace polis {

struct Diagnostic {
  std::string kind;     // short stable key, e.g. "bad-height", "missing-nodes"
  std::string where;    // "aachen.osm.pbf way 123" or "file.fgr:3:7"
  std::string message;  // what was wrong and what was done about it
};

class Diagnostics {
 public:
  // Thread-safe: importers may report from worker threads.
  void warn(std::string kind, std::string where, std::string message);
  std::size_t count() const;
  std::size_t count(const std::string& kind) const;
  std::map<std::string, std::size_t> countsByKind() const;
  std::vector<Diagnostic> all() const;
  // Prints at most `limit` messages, then one line per kind with the remaining count.
  void print(std::FILE* out, std::size_t limit = 20) const;

 private:
  mutable std::mutex m_mutex;
  std::vector<Diagnostic> m_items;
};

}  // namespace polis
