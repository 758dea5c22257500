#include "importers/tag_values.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>

namespace polis {
namespace {

constexpr double kMetresPerFoot = 0.3048;
constexpr double kMetresPerInch = 0.0254;

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }
char toLower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
  return s;
}

void skipSpaces(std::string_view& s) {
  while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
}

std::string lowerCase(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), toLower);
  return out;
}

// Consumes "[+-]digits[(.|,)digits]" (or "[+-][.,]digits") from the front of `s`. The comma is
// read as a decimal separator because many European mappers write "12,5"; thousands separators
// are not used in OSM length tags.
std::optional<double> takeNumber(std::string_view& s) {
  std::string text;
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) {
    if (s[i] == '-') text.push_back('-');
    ++i;
  }
  std::size_t digits = 0;
  while (i < s.size() && isDigit(s[i])) {
    text.push_back(s[i++]);
    ++digits;
  }
  if (i + 1 < s.size() && (s[i] == '.' || s[i] == ',') && isDigit(s[i + 1])) {
    text.push_back('.');
    ++i;
    while (i < s.size() && isDigit(s[i])) {
      text.push_back(s[i++]);
      ++digits;
    }
  }
  if (digits == 0) return std::nullopt;
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  s.remove_prefix(i);
  return value;
}

// Consumes a unit word or symbol ("m", "ft", "'", "\"") and returns it lower-cased.
std::string takeUnit(std::string_view& s) {
  if (!s.empty() && (s.front() == '\'' || s.front() == '"')) {
    // Two apostrophes are a common stand-in for the inch mark.
    if (s.size() >= 2 && s[0] == '\'' && s[1] == '\'') {
      s.remove_prefix(2);
      return "\"";
    }
    std::string unit(1, s.front());
    s.remove_prefix(1);
    return unit;
  }
  std::size_t n = 0;
  while (n < s.size() && std::isalpha(static_cast<unsigned char>(s[n]))) ++n;
  std::string unit = lowerCase(s.substr(0, n));
  s.remove_prefix(n);
  return unit;
}

std::optional<double> metresPerUnit(const std::string& unit) {
  if (unit.empty() || unit == "m" || unit == "meter" || unit == "meters" || unit == "metre" ||
      unit == "metres") {
    return 1.0;
  }
  if (unit == "cm") return 0.01;
  if (unit == "mm") return 0.001;
  if (unit == "km") return 1000.0;
  if (unit == "ft" || unit == "feet" || unit == "foot" || unit == "'") return kMetresPerFoot;
  if (unit == "in" || unit == "inch" || unit == "inches" || unit == "\"") return kMetresPerInch;
  return std::nullopt;
}

bool isFeet(const std::string& unit) { return metresPerUnit(unit) == kMetresPerFoot; }
bool isInches(const std::string& unit) { return metresPerUnit(unit) == kMetresPerInch; }

struct NamedColour {
  std::string_view name;
  uint32_t rgb;
};

// CSS Color Module Level 4 named colours: the 147 CSS3/SVG names plus rebeccapurple.
// clang-format off
constexpr std::array kCssColours = std::to_array<NamedColour>({
    {"aliceblue", 0xf0f8ff}, {"antiquewhite", 0xfaebd7}, {"aqua", 0x00ffff},
    {"aquamarine", 0x7fffd4}, {"azure", 0xf0ffff}, {"beige", 0xf5f5dc}, {"bisque", 0xffe4c4},
    {"black", 0x000000}, {"blanchedalmond", 0xffebcd}, {"blue", 0x0000ff},
    {"blueviolet", 0x8a2be2}, {"brown", 0xa52a2a}, {"burlywood", 0xdeb887},
    {"cadetblue", 0x5f9ea0}, {"chartreuse", 0x7fff00}, {"chocolate", 0xd2691e},
    {"coral", 0xff7f50}, {"cornflowerblue", 0x6495ed}, {"cornsilk", 0xfff8dc},
    {"crimson", 0xdc143c}, {"cyan", 0x00ffff}, {"darkblue", 0x00008b}, {"darkcyan", 0x008b8b},
    {"darkgoldenrod", 0xb8860b}, {"darkgray", 0xa9a9a9}, {"darkgreen", 0x006400},
    {"darkgrey", 0xa9a9a9}, {"darkkhaki", 0xbdb76b}, {"darkmagenta", 0x8b008b},
    {"darkolivegreen", 0x556b2f}, {"darkorange", 0xff8c00}, {"darkorchid", 0x9932cc},
    {"darkred", 0x8b0000}, {"darksalmon", 0xe9967a}, {"darkseagreen", 0x8fbc8f},
    {"darkslateblue", 0x483d8b}, {"darkslategray", 0x2f4f4f}, {"darkslategrey", 0x2f4f4f},
    {"darkturquoise", 0x00ced1}, {"darkviolet", 0x9400d3}, {"deeppink", 0xff1493},
    {"deepskyblue", 0x00bfff}, {"dimgray", 0x696969}, {"dimgrey", 0x696969},
    {"dodgerblue", 0x1e90ff}, {"firebrick", 0xb22222}, {"floralwhite", 0xfffaf0},
    {"forestgreen", 0x228b22}, {"fuchsia", 0xff00ff}, {"gainsboro", 0xdcdcdc},
    {"ghostwhite", 0xf8f8ff}, {"gold", 0xffd700}, {"goldenrod", 0xdaa520}, {"gray", 0x808080},
    {"green", 0x008000}, {"greenyellow", 0xadff2f}, {"grey", 0x808080}, {"honeydew", 0xf0fff0},
    {"hotpink", 0xff69b4}, {"indianred", 0xcd5c5c}, {"indigo", 0x4b0082}, {"ivory", 0xfffff0},
    {"khaki", 0xf0e68c}, {"lavender", 0xe6e6fa}, {"lavenderblush", 0xfff0f5},
    {"lawngreen", 0x7cfc00}, {"lemonchiffon", 0xfffacd}, {"lightblue", 0xadd8e6},
    {"lightcoral", 0xf08080}, {"lightcyan", 0xe0ffff}, {"lightgoldenrodyellow", 0xfafad2},
    {"lightgray", 0xd3d3d3}, {"lightgreen", 0x90ee90}, {"lightgrey", 0xd3d3d3},
    {"lightpink", 0xffb6c1}, {"lightsalmon", 0xffa07a}, {"lightseagreen", 0x20b2aa},
    {"lightskyblue", 0x87cefa}, {"lightslategray", 0x778899}, {"lightslategrey", 0x778899},
    {"lightsteelblue", 0xb0c4de}, {"lightyellow", 0xffffe0}, {"lime", 0x00ff00},
    {"limegreen", 0x32cd32}, {"linen", 0xfaf0e6}, {"magenta", 0xff00ff}, {"maroon", 0x800000},
    {"mediumaquamarine", 0x66cdaa}, {"mediumblue", 0x0000cd}, {"mediumorchid", 0xba55d3},
    {"mediumpurple", 0x9370db}, {"mediumseagreen", 0x3cb371}, {"mediumslateblue", 0x7b68ee},
    {"mediumspringgreen", 0x00fa9a}, {"mediumturquoise", 0x48d1cc}, {"mediumvioletred", 0xc71585},
    {"midnightblue", 0x191970}, {"mintcream", 0xf5fffa}, {"mistyrose", 0xffe4e1},
    {"moccasin", 0xffe4b5}, {"navajowhite", 0xffdead}, {"navy", 0x000080}, {"oldlace", 0xfdf5e6},
    {"olive", 0x808000}, {"olivedrab", 0x6b8e23}, {"orange", 0xffa500}, {"orangered", 0xff4500},
    {"orchid", 0xda70d6}, {"palegoldenrod", 0xeee8aa}, {"palegreen", 0x98fb98},
    {"paleturquoise", 0xafeeee}, {"palevioletred", 0xdb7093}, {"papayawhip", 0xffefd5},
    {"peachpuff", 0xffdab9}, {"peru", 0xcd853f}, {"pink", 0xffc0cb}, {"plum", 0xdda0dd},
    {"powderblue", 0xb0e0e6}, {"purple", 0x800080}, {"rebeccapurple", 0x663399}, {"red", 0xff0000},
    {"rosybrown", 0xbc8f8f}, {"royalblue", 0x4169e1}, {"saddlebrown", 0x8b4513},
    {"salmon", 0xfa8072}, {"sandybrown", 0xf4a460}, {"seagreen", 0x2e8b57}, {"seashell", 0xfff5ee},
    {"sienna", 0xa0522d}, {"silver", 0xc0c0c0}, {"skyblue", 0x87ceeb}, {"slateblue", 0x6a5acd},
    {"slategray", 0x708090}, {"slategrey", 0x708090}, {"snow", 0xfffafa},
    {"springgreen", 0x00ff7f}, {"steelblue", 0x4682b4}, {"tan", 0xd2b48c}, {"teal", 0x008080},
    {"thistle", 0xd8bfd8}, {"tomato", 0xff6347}, {"turquoise", 0x40e0d0}, {"violet", 0xee82ee},
    {"wheat", 0xf5deb3}, {"white", 0xffffff}, {"whitesmoke", 0xf5f5f5}, {"yellow", 0xffff00},
    {"yellowgreen", 0x9acd32},
});
// clang-format on

glm::vec3 linearFromRgb(uint32_t rgb) {
  return {srgbToLinear(static_cast<float>((rgb >> 16) & 0xff) / 255.0f),
          srgbToLinear(static_cast<float>((rgb >> 8) & 0xff) / 255.0f),
          srgbToLinear(static_cast<float>(rgb & 0xff) / 255.0f)};
}

std::optional<uint32_t> parseHex(std::string_view digits) {
  uint32_t value = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value, 16);
  if (ec != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
  return value;
}

struct CompassPoint {
  std::string_view abbreviation;
  double degrees;
};

constexpr std::array kCompassPoints = std::to_array<CompassPoint>({
    {"n", 0.0},
    {"nne", 22.5},
    {"ne", 45.0},
    {"ene", 67.5},
    {"e", 90.0},
    {"ese", 112.5},
    {"se", 135.0},
    {"sse", 157.5},
    {"s", 180.0},
    {"ssw", 202.5},
    {"sw", 225.0},
    {"wsw", 247.5},
    {"w", 270.0},
    {"wnw", 292.5},
    {"nw", 315.0},
    {"nnw", 337.5},
});

// "nne" -> "northnortheast": the spelled-out form once spaces and hyphens are removed.
std::string compassWords(std::string_view abbreviation) {
  auto word = [](char c) -> std::string_view {
    switch (c) {
      case 'n':
        return "north";
      case 'e':
        return "east";
      case 's':
        return "south";
      default:
        return "west";
    }
  };
  std::string out;
  for (char c : abbreviation) out += word(c);
  return out;
}

}  // namespace

float srgbToLinear(float c) {
  if (c <= 0.04045f) return c / 12.92f;
  return std::pow((c + 0.055f) / 1.055f, 2.4f);
}

std::optional<double> parseLength(std::string_view value) {
  std::string_view s = trim(value);
  const auto number = takeNumber(s);
  if (!number) return std::nullopt;
  skipSpaces(s);
  const std::string unit = takeUnit(s);
  const auto scale = metresPerUnit(unit);
  if (!scale) return std::nullopt;
  double metres = *number * *scale;
  skipSpaces(s);
  if (!s.empty() && isFeet(unit)) {
    // Feet followed by inches: 12'6", 12' 6", 12 ft 6 in, 12'6.
    const auto inches = takeNumber(s);
    if (!inches || *inches < 0) return std::nullopt;
    skipSpaces(s);
    const std::string inch_unit = takeUnit(s);
    if (!inch_unit.empty() && !isInches(inch_unit)) return std::nullopt;
    metres += (*number < 0 ? -*inches : *inches) * kMetresPerInch;
    skipSpaces(s);
  }
  if (!s.empty()) return std::nullopt;
  return metres;
}

std::optional<double> parseNumber(std::string_view value) {
  std::string_view s = trim(value);
  const auto number = takeNumber(s);
  if (!number || !s.empty() || *number < 0) return std::nullopt;
  return *number;
}

std::optional<double> parseDirection(std::string_view value) {
  std::string_view s = trim(value);
  if (s.empty()) return std::nullopt;
  if (isDigit(s.front()) || s.front() == '-' || s.front() == '+' || s.front() == '.') {
    const auto number = takeNumber(s);
    if (!number) return std::nullopt;
    skipSpaces(s);
    if (s == "\xC2\xB0" || s == "deg" || s == "degrees") s = {};
    if (!s.empty()) return std::nullopt;
    double degrees = std::fmod(*number, 360.0);
    if (degrees < 0) degrees += 360.0;
    // fmod of a tiny negative number can round to exactly 360.
    return degrees >= 360.0 ? 0.0 : degrees;
  }
  std::string key;
  for (char c : s) {
    if (c != ' ' && c != '-' && c != '_') key.push_back(toLower(c));
  }
  for (const auto& point : kCompassPoints) {
    if (key == point.abbreviation || key == compassWords(point.abbreviation)) return point.degrees;
  }
  return std::nullopt;
}

std::optional<glm::vec3> parseColour(std::string_view value) {
  std::string_view s = trim(value);
  if (s.empty()) return std::nullopt;
  if (s.front() == '#') {
    const std::string_view digits = s.substr(1);
    const auto rgb = parseHex(digits);
    if (!rgb) return std::nullopt;
    if (digits.size() == 6) return linearFromRgb(*rgb);
    if (digits.size() == 3) {
      // #rgb doubles each digit: #f80 == #ff8800.
      const uint32_t r = (*rgb >> 8) & 0xf, g = (*rgb >> 4) & 0xf, b = *rgb & 0xf;
      return linearFromRgb((r * 17) << 16 | (g * 17) << 8 | (b * 17));
    }
    return std::nullopt;
  }
  // Mappers write "light_grey", "light grey", "Light-Grey" for CSS "lightgrey".
  std::string key;
  for (char c : s) {
    if (c != ' ' && c != '-' && c != '_') key.push_back(toLower(c));
  }
  for (const auto& colour : kCssColours) {
    if (key == colour.name) return linearFromRgb(colour.rgb);
  }
  if (s.size() == 6) {
    if (const auto rgb = parseHex(s)) return linearFromRgb(*rgb);
  }
  return std::nullopt;
}

}  // namespace polis
