#include "importers/diagnostics.hpp"

#include <cstdio>

namespace polis {

void Diagnostics::warn(std::string kind, std::string where, std::string message) {
  std::lock_guard lock(m_mutex);
  m_items.push_back({std::move(kind), std::move(where), std::move(message)});
}

std::size_t Diagnostics::count() const {
  std::lock_guard lock(m_mutex);
  return m_items.size();
}

std::size_t Diagnostics::count(const std::string& kind) const {
  std::lock_guard lock(m_mutex);
  std::size_t n = 0;
  for (const auto& d : m_items) n += d.kind == kind;
  return n;
}

std::map<std::string, std::size_t> Diagnostics::countsByKind() const {
  std::lock_guard lock(m_mutex);
  std::map<std::string, std::size_t> counts;
  for (const auto& d : m_items) ++counts[d.kind];
  return counts;
}

std::vector<Diagnostic> Diagnostics::all() const {
  std::lock_guard lock(m_mutex);
  return m_items;
}

void Diagnostics::print(std::FILE* out, std::size_t limit) const {
  std::lock_guard lock(m_mutex);
  std::size_t shown = 0;
  for (const auto& d : m_items) {
    if (shown++ >= limit) break;
    std::fprintf(out, "warning: %s: %s [%s]\n", d.where.c_str(), d.message.c_str(), d.kind.c_str());
  }
  if (m_items.size() > limit) {
    std::map<std::string, std::size_t> counts;
    for (const auto& d : m_items) ++counts[d.kind];
    std::fprintf(out, "warning: %zu more warnings not shown; totals by kind:\n",
                 m_items.size() - limit);
    for (const auto& [kind, n] : counts) std::fprintf(out, "  %-24s %zu\n", kind.c_str(), n);
  }
}

}  // namespace polis
