#include "environment/civil_time.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <vector>

namespace polis {
namespace {

// Reads `count` digits at `pos`; false (and the column in `error`) on anything else.
bool readDigits(std::string_view text, size_t& pos, int count, int& value, std::string& error) {
  value = 0;
  for (int i = 0; i < count; ++i, ++pos) {
    if (pos >= text.size() || !std::isdigit(static_cast<unsigned char>(text[pos]))) {
      error = "time '" + std::string(text) + "': expected a digit at column " +
              std::to_string(pos + 1) + " (format YYYY-MM-DDTHH:MM[:SS])";
      return false;
    }
    value = value * 10 + (text[pos] - '0');
  }
  return true;
}

bool expect(std::string_view text, size_t& pos, std::string_view accepted, std::string& error) {
  if (pos < text.size() && accepted.find(text[pos]) != std::string_view::npos) {
    ++pos;
    return true;
  }
  error = "time '" + std::string(text) + "': expected '" + std::string(1, accepted[0]) +
          "' at column " + std::to_string(pos + 1) + " (format YYYY-MM-DDTHH:MM[:SS])";
  return false;
}

int64_t utcSeconds(const CivilTime& t) {
  using namespace std::chrono;
  const sys_days days{year{t.year} / month{unsigned(t.month)} / day{unsigned(t.day)}};
  return int64_t(days.time_since_epoch().count()) * 86400 + t.hour * 3600 + t.minute * 60 +
         t.second;
}

// Names as the tz database spells them; rejecting "..", absolute paths and odd characters keeps
// the lookup inside the zoneinfo directory.
bool plausibleZoneName(std::string_view zone) {
  if (zone.empty() || zone.front() == '/' || zone.find("..") != std::string_view::npos) return false;
  return std::all_of(zone.begin(), zone.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '/' || c == '_' || c == '-' ||
           c == '+';
  });
}

bool isTzif(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char magic[4]{};
  return in.read(magic, 4) && std::string_view(magic, 4) == "TZif";
}

// Sets TZ for the scope and restores the previous value (or its absence) afterwards.
class ScopedTz {
 public:
  explicit ScopedTz(const std::string& value) {
    if (const char* old = std::getenv("TZ")) m_old = old;
    setenv("TZ", value.c_str(), 1);
    tzset();
  }
  ~ScopedTz() {
    if (m_old) setenv("TZ", m_old->c_str(), 1);
    else unsetenv("TZ");
    tzset();
  }

 private:
  std::optional<std::string> m_old;
};

}  // namespace

std::optional<CivilTime> parseCivilTime(std::string_view text, std::string& error) {
  CivilTime t;
  size_t pos = 0;
  if (!readDigits(text, pos, 4, t.year, error) || !expect(text, pos, "-", error) ||
      !readDigits(text, pos, 2, t.month, error) || !expect(text, pos, "-", error) ||
      !readDigits(text, pos, 2, t.day, error) || !expect(text, pos, "T ", error) ||
      !readDigits(text, pos, 2, t.hour, error) || !expect(text, pos, ":", error) ||
      !readDigits(text, pos, 2, t.minute, error))
    return std::nullopt;
  if (pos < text.size()) {
    if (!expect(text, pos, ":", error) || !readDigits(text, pos, 2, t.second, error))
      return std::nullopt;
  }
  if (pos != text.size()) {
    error = "time '" + std::string(text) + "': unexpected '" + std::string(1, text[pos]) +
            "' at column " + std::to_string(pos + 1) + " (format YYYY-MM-DDTHH:MM[:SS])";
    return std::nullopt;
  }
  using namespace std::chrono;
  const year_month_day date{year{t.year}, month{unsigned(t.month)}, day{unsigned(t.day)}};
  if (!date.ok()) {
    error = "time '" + std::string(text) + "': no such date";
    return std::nullopt;
  }
  if (t.hour > 23 || t.minute > 59 || t.second > 59) {
    error = "time '" + std::string(text) + "': hour, minute or second out of range";
    return std::nullopt;
  }
  return t;
}

std::filesystem::path defaultZoneinfoDir() {
  if (const char* dir = std::getenv("TZDIR"); dir && *dir) return dir;
  return "/usr/share/zoneinfo";
}

std::optional<int> parseUtcOffsetSeconds(std::string_view zone, std::string& error) {
  if (zone == "Z" || zone == "UTC" || zone == "utc" || zone == "GMT") return 0;
  if (zone.empty() || (zone[0] != '+' && zone[0] != '-')) return std::nullopt;
  const int sign = zone[0] == '-' ? -1 : 1;
  std::string_view rest = zone.substr(1);
  int hours = 0, minutes = 0;
  auto digits = [](std::string_view s) {
    return !s.empty() && std::all_of(s.begin(), s.end(),
                                     [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
  };
  const size_t colon = rest.find(':');
  if (colon != std::string_view::npos && digits(rest.substr(0, colon)) &&
      rest.size() - colon - 1 == 2 && digits(rest.substr(colon + 1)) && colon <= 2) {
    hours = std::stoi(std::string(rest.substr(0, colon)));
    minutes = std::stoi(std::string(rest.substr(colon + 1)));
  } else if (digits(rest) && rest.size() <= 2) {
    hours = std::stoi(std::string(rest));
  } else if (digits(rest) && rest.size() == 4) {
    hours = std::stoi(std::string(rest.substr(0, 2)));
    minutes = std::stoi(std::string(rest.substr(2)));
  } else {
    error = "time zone '" + std::string(zone) + "': offset must be +HH, +HHMM or +HH:MM";
    return std::nullopt;
  }
  if (hours > 14 || minutes > 59) {
    error = "time zone '" + std::string(zone) + "': offset beyond +-14:00";
    return std::nullopt;
  }
  return sign * (hours * 3600 + minutes * 60);
}

std::optional<int64_t> civilToUtc(const CivilTime& local, std::string_view zone, std::string& error,
                                  const std::filesystem::path& zoneinfo_dir) {
  error.clear();
  if (auto offset = parseUtcOffsetSeconds(zone, error)) return utcSeconds(local) - *offset;
  if (!error.empty()) return std::nullopt;
  if (!plausibleZoneName(zone)) {
    error = "time zone '" + std::string(zone) + "': not an IANA zone name or a UTC offset";
    return std::nullopt;
  }
  const std::filesystem::path file = zoneinfo_dir / std::string(zone);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec) || !isTzif(file)) {
    error = "time zone '" + std::string(zone) + "': unknown (no TZif file " + file.string() + ")";
    return std::nullopt;
  }
  // mktime reads the zone's rules (transitions and the POSIX footer for later years) for us.
  const ScopedTz scoped(":" + std::filesystem::absolute(file).string());
  std::vector<int64_t> candidates;
  for (int dst : {1, 0}) {
    std::tm tm{};
    tm.tm_year = local.year - 1900;
    tm.tm_mon = local.month - 1;
    tm.tm_mday = local.day;
    tm.tm_hour = local.hour;
    tm.tm_min = local.minute;
    tm.tm_sec = local.second;
    tm.tm_isdst = dst;
    const std::time_t t = std::mktime(&tm);
    if (t == std::time_t(-1) && tm.tm_year != 69) continue;
    std::tm back{};
    localtime_r(&t, &back);
    // Only a reading that maps back onto the same wall-clock time exists in this zone.
    if (back.tm_year == local.year - 1900 && back.tm_mon == local.month - 1 &&
        back.tm_mday == local.day && back.tm_hour == local.hour && back.tm_min == local.minute &&
        back.tm_sec == local.second)
      candidates.push_back(int64_t(t));
  }
  if (candidates.empty()) {
    error = "time: " + std::to_string(local.hour) + ":" + (local.minute < 10 ? "0" : "") +
            std::to_string(local.minute) + " does not exist in " + std::string(zone) +
            " on that date (clocks skip it)";
    return std::nullopt;
  }
  return *std::min_element(candidates.begin(), candidates.end());
}

}  // namespace polis
