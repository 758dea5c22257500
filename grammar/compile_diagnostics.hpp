#pragma once
// Compiler diagnostics: values, never exceptions, at the grammar API.
#include <cstdint>
#include <algorithm>
#include <string>
#include <vector>

namespace polis::grammar {

enum class Severity : uint32_t { Warning, Error };

struct SourceLoc {
  uint32_t line = 0;  // 1-based; 0 when the message concerns a whole file
  uint32_t column = 0;
};

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string file;  // as given to the compiler (path or display name)
  SourceLoc loc;
  std::string message;  // "expected ':', found '|'"
};

// "file:line:col: error: message" (or "file: error: message" without a location).
std::string formatDiagnostic(const Diagnostic& d);
// All diagnostics, one per line, in the order reported.
std::string formatDiagnostics(const std::vector<Diagnostic>& diagnostics);
bool hasErrors(const std::vector<Diagnostic>& diagnostics);

// Collects diagnostics for one file; caps the count so hostile input cannot flood the output.
class DiagnosticSink {
 public:
  explicit DiagnosticSink(std::string file, std::vector<Diagnostic>& out) : m_file(std::move(file)), m_out(out) {}
  void error(SourceLoc loc, std::string message) { add(Severity::Error, loc, std::move(message)); }
  void warning(SourceLoc loc, std::string message) { add(Severity::Warning, loc, std::move(message)); }
  const std::string& file() const { return m_file; }
  uint32_t errorCount() const { return m_errors; }
  // More than this many diagnostics per file are dropped after one "too many errors" line.
  static constexpr uint32_t kMaxPerFile = 50;

 private:
  void add(Severity s, SourceLoc loc, std::string message);
  std::string m_file;
  std::vector<Diagnostic>& m_out;
  uint32_t m_count = 0;
  uint32_t m_errors = 0;
};

}  // namespace polis::grammar
