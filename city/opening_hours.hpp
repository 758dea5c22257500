#pragma once
// OSM opening_hours=* in its common forms, for switching shop lights on and off by the local
// time of the frame. Pure parsing, no I/O.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace polis {

inline constexpr std::size_t kMaxOpeningSpansPerDay = 4;

// When a place is open, per weekday (0 Monday .. 6 Sunday). Spans are minutes since that day's
// midnight, start < end <= 48 * 60: a span past 24:00 goes on into the next morning.
struct OpeningHours {
  struct Span {
    uint16_t start_min = 0, end_min = 0;
    bool operator==(const Span&) const = default;
  };
  struct Day {
    uint8_t count = 0;
    std::array<Span, kMaxOpeningSpansPerDay> spans{};
    bool operator==(const Day&) const = default;
  };
  std::array<Day, 7> days{};

  // Open at `hour` (local, [0, 24), fractions are minutes) on `weekday` (0 Monday; taken
  // modulo 7), counting the previous day's spans that run past midnight.
  bool isOpen(int weekday, double hour) const;
  bool operator==(const OpeningHours&) const = default;
};

// Every day open all hours (24/7).
OpeningHours alwaysOpen();
// What a shop without a readable opening_hours gets: every day 08:00-22:00, matching the
// shop-front glow of shaders/shared/window_light.glsl (lit until 22:00).
OpeningHours defaultShopHours();

// Parses the common forms: "24/7"; rules separated by ';' (or ',' before a weekday), each an
// optional weekday selector ("Mo-Fr", "Mo,We,Fr", "Sa-Mo") and either time spans
// ("09:00-12:30,14:00-18:00", "18:00-02:00" past midnight, "22:00-26:00") or "off"/"closed".
// A rule naming days replaces what earlier rules said for those days; one without days applies
// to all; holiday rules ("PH off", "SH ...") and holidays in a day list ("Su,PH off") are
// skipped, the frame's day being an ordinary one; a comment in place of times ("Sa \"by
// appointment\"") closes those days; a fallback rule after "||" is skipped. Anything else
// (months, dates, sunrise, "Sa[1]", "+"): nullopt, with the reason and the column (1-based) in
// `error` when given.
std::optional<OpeningHours> parseOpeningHours(std::string_view text, std::string* error = nullptr);

}  // namespace polis
