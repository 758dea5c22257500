#pragma once
// Local civil time ("2024-06-21T20:30" in "Europe/Berlin" or "+02:00") -> a UTC instant.
// IANA zones are read from the system's zoneinfo (TZif files) through the C library, since
// g++ 12's libstdc++ has no std::chrono::tzdb. Errors are status + message, never exceptions.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace polis {

struct CivilTime {
  int year = 2000, month = 1, day = 1;  // proleptic Gregorian
  int hour = 12, minute = 0, second = 0;
  double hourOfDay() const { return hour + minute / 60.0 + second / 3600.0; }
};

// "YYYY-MM-DDTHH:MM" or "YYYY-MM-DDTHH:MM:SS" ('T' or one space). std::nullopt with `error`
// naming the 1-based column of the first bad character, or the field out of range.
std::optional<CivilTime> parseCivilTime(std::string_view text, std::string& error);

// $TZDIR, else /usr/share/zoneinfo.
std::filesystem::path defaultZoneinfoDir();

// Seconds since 1970-01-01T00:00Z of `local` in `zone`: "UTC", "Z", a fixed offset ("+02:00",
// "-0530", "+2"), or an IANA name ("Europe/Berlin") looked up under `zoneinfo_dir`. A local
// time inside a daylight-saving gap is an error; one repeated at the autumn change takes the
// first (daylight) occurrence. Not thread-safe with other users of TZ/localtime: call it
// before starting worker threads.
std::optional<int64_t> civilToUtc(const CivilTime& local, std::string_view zone, std::string& error,
                                  const std::filesystem::path& zoneinfo_dir = defaultZoneinfoDir());

// Fixed offsets only ("+02:00", "Z"): std::nullopt when `zone` is not one (no error then).
std::optional<int> parseUtcOffsetSeconds(std::string_view zone, std::string& error);

}  // namespace polis
