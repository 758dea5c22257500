// The display mapping (engine/tonemap.hpp, shaders/shared/tonemap.glsl): identity below the
// shoulder, a smooth monotone roll-off under 1 above it, the CPU and GLSL constants alike.
#include "engine/tonemap.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace polis {
namespace {

TEST(Tonemap, MidTonesUntouched) {
  for (float v : {0.0f, 0.01f, 0.18f, 0.5f, 0.75f}) {
    const glm::vec3 c(v, v * 0.5f, v * 0.25f);
    EXPECT_EQ(tonemap(c), c);
  }
}

TEST(Tonemap, HighlightsRollOffBelowOne) {
  float previous = tonemap(glm::vec3(kTonemapStart)).r;
  EXPECT_NEAR(previous, kTonemapStart, 1e-6);  // continuous at the shoulder
  for (float v = kTonemapStart + 0.01f; v < 50.0f; v *= 1.05f) {
    const float mapped = tonemap(glm::vec3(v)).r;
    EXPECT_GT(mapped, previous);
    EXPECT_LT(mapped, 1.0f);
    previous = mapped;
  }
  EXPECT_GT(previous, 0.99f);
  // A saturated bright colour keeps its hue order but desaturates towards white.
  const glm::vec3 sun = tonemap(glm::vec3(4.0f, 2.0f, 1.0f));
  EXPECT_GT(sun.r, sun.g);
  EXPECT_GT(sun.g, sun.b);
  EXPECT_GT(sun.b / sun.r, 0.25f);
}

float glslConstant(const std::string& text, const std::string& name) {
  const auto at = text.find("const float " + name + " = ");
  if (at == std::string::npos) return -1.0f;
  return std::stof(text.substr(at + name.size() + 15));
}

TEST(Tonemap, ShaderUsesTheSameCurve) {
  std::ifstream file(std::string(POLIS_SOURCE_DIR) + "/shaders/shared/tonemap.glsl");
  ASSERT_TRUE(file) << "shaders/shared/tonemap.glsl";
  std::stringstream text;
  text << file.rdbuf();
  EXPECT_FLOAT_EQ(glslConstant(text.str(), "kTonemapStart"), kTonemapStart);
  EXPECT_FLOAT_EQ(glslConstant(text.str(), "kTonemapDesaturation"), kTonemapDesaturation);
}

}  // namespace
}  // namespace polis
