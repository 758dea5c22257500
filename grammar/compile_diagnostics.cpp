#include "grammar/compile_diagnostics.hpp"

namespace polis::grammar {

std::string formatDiagnostic(const Diagnostic& d) {
  std::string s = d.file;
  if (d.loc.line > 0) s += ":" + std::to_string(d.loc.line) + ":" + std::to_string(d.loc.column);
  s += d.severity == Severity::Error ? ": error: " : ": warning: ";
  return s + d.message;
}

std::string formatDiagnostics(const std::vector<Diagnostic>& diagnostics) {
  std::string s;
  for (const auto& d : diagnostics) s += formatDiagnostic(d) + "\n";
  return s;
}

bool hasErrors(const std::vector<Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics)
    if (d.severity == Severity::Error) return true;
  return false;
}

void DiagnosticSink::add(Severity s, SourceLoc loc, std::string message) {
  if (s == Severity::Error) ++m_errors;
  ++m_count;
  if (m_count > kMaxPerFile + 1) return;
  if (m_count == kMaxPerFile + 1) {
    m_out.push_back({Severity::Error, m_file, {}, "too many diagnostics, the rest are not shown"});
    m_errors = std::max(m_errors, 1u);
    return;
  }
  m_out.push_back({s, m_file, loc, std::move(message)});
}

}  // namespace polis::grammar
