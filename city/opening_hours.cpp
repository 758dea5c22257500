#include "city/opening_hours.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <vector>

namespace polis {
namespace {

constexpr std::array<std::string_view, 7> kDayNames{"Mo", "Tu", "We", "Th", "Fr", "Sa", "Su"};

// A cursor over the text that remembers where it failed, for "column N: ..." messages.
class Cursor {
 public:
  explicit Cursor(std::string_view text) : m_text(text) {}
  void skipSpaces() {
    while (m_pos < m_text.size() && std::isspace(static_cast<unsigned char>(m_text[m_pos]))) ++m_pos;
  }
  bool atEnd() {
    skipSpaces();
    return m_pos >= m_text.size();
  }
  char peek() {
    skipSpaces();
    return m_pos < m_text.size() ? m_text[m_pos] : '\0';
  }
  bool accept(char c) {
    if (peek() != c) return false;
    ++m_pos;
    return true;
  }
  bool acceptWord(std::string_view word) {
    skipSpaces();
    if (m_text.substr(m_pos, word.size()) != word) return false;
    const std::size_t after = m_pos + word.size();
    if (after < m_text.size() && std::isalpha(static_cast<unsigned char>(m_text[after]))) return false;
    m_pos = after;
    return true;
  }
  std::optional<int> day() {
    skipSpaces();
    for (int d = 0; d < 7; ++d)
      if (m_text.substr(m_pos, 2) == kDayNames[d] &&
          (m_pos + 2 >= m_text.size() || !std::isalpha(static_cast<unsigned char>(m_text[m_pos + 2])))) {
        m_pos += 2;
        return d;
      }
    return std::nullopt;
  }
  // HH:MM with HH up to 48 (times past midnight written as 26:00).
  std::optional<int> time() {
    skipSpaces();
    std::size_t p = m_pos;
    int hours = 0, digits = 0;
    while (p < m_text.size() && std::isdigit(static_cast<unsigned char>(m_text[p])) && digits < 2) {
      hours = hours * 10 + (m_text[p++] - '0');
      ++digits;
    }
    if (digits == 0 || p >= m_text.size() || m_text[p] != ':') return std::nullopt;
    ++p;
    if (p + 2 > m_text.size() || !std::isdigit(static_cast<unsigned char>(m_text[p])) ||
        !std::isdigit(static_cast<unsigned char>(m_text[p + 1])))
      return std::nullopt;
    const int minutes = (m_text[p] - '0') * 10 + (m_text[p + 1] - '0');
    if (minutes >= 60 || hours > 48 || (hours == 48 && minutes > 0)) return std::nullopt;
    m_pos = p + 2;
    return hours * 60 + minutes;
  }
  std::size_t column() const { return m_pos + 1; }
  // A "comment" (by appointment, ...): true when one was skipped.
  bool skipComment() {
    if (peek() != '"') return false;
    const std::size_t close = m_text.find('"', m_pos + 1);
    m_pos = close == std::string_view::npos ? m_text.size() : close + 1;
    return true;
  }
  // Past everything up to the next ';' (left for the caller).
  void skipRule() {
    while (m_pos < m_text.size() && m_text[m_pos] != ';') ++m_pos;
  }

 private:
  std::string_view m_text;
  std::size_t m_pos = 0;
};

bool fail(std::string* error, const Cursor& at, const std::string& what) {
  if (error) *error = "column " + std::to_string(at.column()) + ": " + what;
  return false;
}

// Weekday selector: ranges and single days separated by ','. Sets `days` bits; false when the
// rule starts with no day at all (then it applies to every day).
bool weekdays(Cursor& c, uint8_t& days) {
  days = 0;
  std::optional<int> first = c.day();
  if (!first) return false;
  while (true) {
    int last = *first;
    if (c.accept('-')) {
      const std::optional<int> end = c.day();
      if (!end) return true;  // caught by the caller: days set, then junk
      last = *end;
    }
    for (int d = *first;; d = (d + 1) % 7) {  // Sa-Mo wraps over the week's end
      days |= uint8_t(1u << d);
      if (d == last) break;
    }
    // ',' continues the selector only when a day follows; else it separates time spans.
    // Holidays in the list ("Su,PH off") drop out: the frame's day is an ordinary one.
    while (true) {
      if (c.peek() != ',') return true;
      Cursor probe = c;
      probe.accept(',');
      if (probe.acceptWord("PH") || probe.acceptWord("SH")) {
        c = probe;
        continue;
      }
      first = probe.day();
      if (!first) return true;
      c = probe;
      break;
    }
  }
}

bool parseRule(Cursor& c, OpeningHours& hours, std::string* error) {
  if (c.acceptWord("24/7")) {
    hours = alwaysOpen();
    return true;
  }
  // Public and school holiday rules (PH off, SH 10:00-12:00) say nothing about ordinary days,
  // which is what a frame's weekday is.
  if (c.acceptWord("PH") || c.acceptWord("SH")) {
    Cursor probe = c;
    // "PH,Su off": the days after the holiday still count.
    if (!(probe.accept(',') && probe.day())) {
      c.skipRule();
      return true;
    }
    c.accept(',');
  }
  uint8_t days = 0;
  if (!weekdays(c, days)) days = 0x7F;
  std::vector<OpeningHours::Span> spans;
  if (c.acceptWord("off") || c.acceptWord("closed") || c.skipComment()) {
    // closed: no spans. A comment instead of times ("Sa \"by appointment\"") is no hours a
    // passer-by would find the shop lit in.
  } else {
    do {
      const std::optional<int> start = c.time();
      if (!start) return fail(error, c, "expected a weekday, HH:MM, 'off' or '24/7'");
      if (!c.accept('-')) return fail(error, c, "expected '-' after the opening time");
      const std::optional<int> end_time = c.time();
      if (!end_time) return fail(error, c, "expected the closing time HH:MM");
      int end = *end_time;
      if (end <= *start) end += 24 * 60;  // 18:00-02:00: open past midnight
      if (end > 48 * 60 || end - *start > 24 * 60)
        return fail(error, c, "a span longer than a day");
      if (*start >= 24 * 60) return fail(error, c, "opening time past 24:00");
      spans.push_back({uint16_t(*start), uint16_t(end)});
      if (spans.size() > kMaxOpeningSpansPerDay)
        return fail(error, c, "more than " + std::to_string(kMaxOpeningSpansPerDay) + " spans a day");
    } while (c.peek() == ',' && [&] {
      Cursor probe = c;
      probe.accept(',');
      if (probe.day()) return false;  // ", Sa 10:00-14:00" starts the next rule
      c.accept(',');
      return true;
    }());
  }
  c.skipComment();  // "Su off \"except fairs\"": the rule stands as written
  for (int d = 0; d < 7; ++d) {
    if ((days & (1u << d)) == 0) continue;
    OpeningHours::Day& day = hours.days[d];
    day.count = uint8_t(spans.size());
    for (std::size_t i = 0; i < spans.size(); ++i) day.spans[i] = spans[i];
  }
  return true;
}

}  // namespace

bool OpeningHours::isOpen(int weekday, double hour) const {
  const int today = ((weekday % 7) + 7) % 7;
  const double minute = std::clamp(hour, 0.0, 24.0) * 60.0;
  const Day& day = days[today];
  for (int i = 0; i < day.count; ++i)
    if (minute >= day.spans[i].start_min && minute < day.spans[i].end_min) return true;
  const Day& yesterday = days[(today + 6) % 7];
  for (int i = 0; i < yesterday.count; ++i)
    if (minute + 1440.0 >= yesterday.spans[i].start_min && minute + 1440.0 < yesterday.spans[i].end_min)
      return true;
  return false;
}

OpeningHours alwaysOpen() {
  OpeningHours hours;
  for (OpeningHours::Day& day : hours.days) {
    day.count = 1;
    day.spans[0] = {0, 24 * 60};
  }
  return hours;
}

OpeningHours defaultShopHours() {
  OpeningHours hours;
  for (OpeningHours::Day& day : hours.days) {
    day.count = 1;
    day.spans[0] = {8 * 60, 22 * 60};
  }
  return hours;
}

std::optional<OpeningHours> parseOpeningHours(std::string_view text, std::string* error) {
  Cursor c(text);
  if (c.atEnd()) {
    fail(error, c, "empty");
    return std::nullopt;
  }
  OpeningHours hours;
  while (true) {
    if (!parseRule(c, hours, error)) return std::nullopt;
    if (c.atEnd()) return hours;
    // A fallback rule ("|| \"by appointment\"") only covers what the rules before it leave
    // open, which for the lights is closed: skipped.
    if (c.peek() == '|') {
      c.skipRule();
      if (c.atEnd()) return hours;
    }
    // ';' separates rules; so does ',' when a weekday follows (parseRule left it there).
    if (!c.accept(';') && !c.accept(',')) {
      fail(error, c, "unexpected '" + std::string(1, c.peek()) + "'");
      return std::nullopt;
    }
    if (c.atEnd()) return hours;  // a trailing ';'
  }
}

}  // namespace polis
