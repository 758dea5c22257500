#include "importers/tag_values.hpp"

#include <gtest/gtest.h>

namespace polis {
namespace {

void expectLength(const char* text, double metres) {
  const auto value = parseLength(text);
  ASSERT_TRUE(value.has_value()) << text;
  EXPECT_NEAR(*value, metres, 1e-9) << text;
}

TEST(ParseLength, PlainAndMetric) {
  expectLength("12", 12.0);
  expectLength("12.5", 12.5);
  expectLength("12 m", 12.0);
  expectLength("12m", 12.0);
  expectLength("12,5", 12.5);
  expectLength("12.5 metres", 12.5);
  expectLength("1200 cm", 12.0);
  expectLength("12000 mm", 12.0);
  expectLength("0.012 km", 12.0);
  expectLength("3 km", 3000.0);
  expectLength("  12  ", 12.0);
  expectLength("\t7 M ", 7.0);
  expectLength(".5", 0.5);
  expectLength("-5", -5.0);  // parsed; the importer rejects it as negative
}

TEST(ParseLength, Imperial) {
  expectLength("40'", 40 * 0.3048);
  expectLength("40 ft", 40 * 0.3048);
  expectLength("40 feet", 40 * 0.3048);
  expectLength("12'6\"", 12 * 0.3048 + 6 * 0.0254);
  expectLength("12' 6\"", 12 * 0.3048 + 6 * 0.0254);
  expectLength("12 ft 6 in", 12 * 0.3048 + 6 * 0.0254);
  expectLength("12ft6in", 12 * 0.3048 + 6 * 0.0254);
  expectLength("6\"", 6 * 0.0254);
  expectLength("6 in", 6 * 0.0254);
}

TEST(ParseLength, Garbage) {
  for (const char* text :
       {"",    " ",   "tall",  "m",      "12 m tall", "12..5", "12;15", "12 m 6", "1,234.5", "nan",
        "inf", "1e3", "12 mi", "12 m m", "12'6 m",    "abc12", "~10",   "12-15",  "+",       "-"}) {
    EXPECT_FALSE(parseLength(text).has_value()) << '"' << text << '"';
  }
}

TEST(ParseNumber, Values) {
  EXPECT_DOUBLE_EQ(*parseNumber("3"), 3.0);
  EXPECT_DOUBLE_EQ(*parseNumber("3.5"), 3.5);
  EXPECT_DOUBLE_EQ(*parseNumber("3,5"), 3.5);
  EXPECT_DOUBLE_EQ(*parseNumber(" 0 "), 0.0);
  for (const char* text : {"", "-1", "three", "3 levels", "3;4", "3.", "2-3"}) {
    EXPECT_FALSE(parseNumber(text).has_value()) << '"' << text << '"';
  }
}

TEST(ParseDirection, DegreesAndCompass) {
  EXPECT_DOUBLE_EQ(*parseDirection("45"), 45.0);
  EXPECT_DOUBLE_EQ(*parseDirection("0"), 0.0);
  EXPECT_DOUBLE_EQ(*parseDirection("360"), 0.0);
  EXPECT_DOUBLE_EQ(*parseDirection("-90"), 270.0);
  EXPECT_DOUBLE_EQ(*parseDirection("450"), 90.0);
  EXPECT_DOUBLE_EQ(*parseDirection("12,5"), 12.5);
  EXPECT_DOUBLE_EQ(*parseDirection("45\xC2\xB0"), 45.0);
  const std::pair<const char*, double> compass[] = {
      {"N", 0},    {"NNE", 22.5},  {"NE", 45},  {"ENE", 67.5},  {"E", 90},   {"ESE", 112.5},
      {"SE", 135}, {"SSE", 157.5}, {"S", 180},  {"SSW", 202.5}, {"SW", 225}, {"WSW", 247.5},
      {"W", 270},  {"WNW", 292.5}, {"NW", 315}, {"NNW", 337.5}};
  for (const auto& [text, degrees] : compass) {
    ASSERT_TRUE(parseDirection(text).has_value()) << text;
    EXPECT_DOUBLE_EQ(*parseDirection(text), degrees) << text;
  }
  EXPECT_DOUBLE_EQ(*parseDirection("ne"), 45.0);
  EXPECT_DOUBLE_EQ(*parseDirection("north"), 0.0);
  EXPECT_DOUBLE_EQ(*parseDirection("South"), 180.0);
  EXPECT_DOUBLE_EQ(*parseDirection("north-east"), 45.0);
  EXPECT_DOUBLE_EQ(*parseDirection("northeast"), 45.0);
  EXPECT_DOUBLE_EQ(*parseDirection("south west"), 225.0);
  EXPECT_DOUBLE_EQ(*parseDirection("north-northwest"), 337.5);
  for (const char* text : {"", "up", "NEE", "northish", "45 m", "N45"}) {
    EXPECT_FALSE(parseDirection(text).has_value()) << '"' << text << '"';
  }
}

void expectColour(const char* text, glm::vec3 linear) {
  const auto value = parseColour(text);
  ASSERT_TRUE(value.has_value()) << text;
  EXPECT_NEAR(value->r, linear.r, 1e-5f) << text;
  EXPECT_NEAR(value->g, linear.g, 1e-5f) << text;
  EXPECT_NEAR(value->b, linear.b, 1e-5f) << text;
}

glm::vec3 linearOf(int r, int g, int b) {
  return {srgbToLinear(r / 255.0f), srgbToLinear(g / 255.0f), srgbToLinear(b / 255.0f)};
}

TEST(ParseColour, NamesAndHex) {
  expectColour("red", {1, 0, 0});
  expectColour("white", {1, 1, 1});
  expectColour("black", {0, 0, 0});
  expectColour("brown", linearOf(0xa5, 0x2a, 0x2a));
  expectColour("lightgrey", linearOf(0xd3, 0xd3, 0xd3));
  expectColour("light_grey", linearOf(0xd3, 0xd3, 0xd3));
  expectColour("light grey", linearOf(0xd3, 0xd3, 0xd3));
  expectColour("Light-Gray", linearOf(0xd3, 0xd3, 0xd3));
  expectColour("dark_slate_grey", linearOf(0x2f, 0x4f, 0x4f));
  expectColour("lightgoldenrodyellow", linearOf(0xfa, 0xfa, 0xd2));
  expectColour("rebeccapurple", linearOf(0x66, 0x33, 0x99));
  expectColour("yellowgreen", linearOf(0x9a, 0xcd, 0x32));
  expectColour("#a52a2a", linearOf(0xa5, 0x2a, 0x2a));
  expectColour("#A52A2A", linearOf(0xa5, 0x2a, 0x2a));
  expectColour("a52a2a", linearOf(0xa5, 0x2a, 0x2a));
  expectColour("#f80", linearOf(0xff, 0x88, 0x00));
  expectColour(" #fff ", {1, 1, 1});
}

TEST(ParseColour, Garbage) {
  for (const char* text : {"", "#", "#ff", "#ffff", "#fffffff", "#ggg", "#12345g", "blurple",
                           "reddish", "12345", "fff", "#fff;#000", "red;white", "0x112233"}) {
    EXPECT_FALSE(parseColour(text).has_value()) << '"' << text << '"';
  }
}

TEST(SrgbToLinear, KnownValues) {
  EXPECT_FLOAT_EQ(srgbToLinear(0.0f), 0.0f);
  EXPECT_FLOAT_EQ(srgbToLinear(1.0f), 1.0f);
  EXPECT_NEAR(srgbToLinear(0.5f), 0.214041f, 1e-5f);
  EXPECT_NEAR(srgbToLinear(0.04f), 0.04f / 12.92f, 1e-7f);
}

}  // namespace
}  // namespace polis
