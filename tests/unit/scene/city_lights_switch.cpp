// The city's lights through the scene's translation: switched on by darkness and opening
// hours (city/light_sources.hpp lightIsOn), and the shading header's facade material table
// against grammar::Material.
#include <gtest/gtest.h>

#include "city/opening_hours.hpp"
#include "engine/renderer.hpp"
#include "grammar/terminal_info.hpp"
#include "scene/city_inputs.hpp"
#include "tests/unit/engine/test_meshes.hpp"

namespace polis {
namespace {

// lighting.glsl's kFacadeRoughness is indexed by these ids; metal is 8.
static_assert(uint32_t(grammar::Material::Wall) == 0 && uint32_t(grammar::Material::Glass) == 5 &&
              uint32_t(grammar::Material::Metal) == 8 && uint32_t(grammar::Material::Roof) == 12 &&
              grammar::kMaterialCount == 13);

TEST(CityLights, SwitchByNightAndOpeningHours) {
  auto renderer = Renderer::create({.validate = true, .gpu_name = {}});
  test::TestMesh mesh;
  test::addBox(mesh, {-5, -5, 0}, {5, 5, 10}, {0.5f, 0.5f, 0.5f});
  setBuildings(*renderer, {mesh.input(), {}});
  Camera camera;
  camera.position = {0, -60, 15};
  camera.heading_deg = 10;
  camera.pitch_deg = -12;
  FrameOptions options;
  options.width = 96;
  options.height = 54;

  LightSet set;
  set.hours.push_back(*parseOpeningHours("Mo-Sa 09:00-20:00; Su off"));
  LightSource lamp;
  lamp.position = {0, -20, 6};
  lamp.min_night = 0.3f;
  LightSource shop = lamp;
  shop.hours = 0;
  shop.min_night = 0.1f;
  set.lights = {lamp, shop};
  setCityLights(*renderer, set);
  options.night = 0;
  EXPECT_EQ(renderer->render(camera, options).lights_on, 0u);  // by day nothing is on
  options.night = 1;
  options.local_hour = 19;
  options.weekday = 2;
  EXPECT_EQ(renderer->render(camera, options).lights_on, 2u);
  options.local_hour = 21;
  EXPECT_EQ(renderer->render(camera, options).lights_on, 1u);  // the shop closed
  options.local_hour = 19;
  options.weekday = 6;
  EXPECT_EQ(renderer->render(camera, options).lights_on, 1u);  // Sunday off
  options.night = 0.2f;
  EXPECT_EQ(renderer->render(camera, options).lights_on, 0u);  // dusk: the lamp waits for 0.3
  EXPECT_EQ(renderer->validationMessageCount(), 0u);
}

}  // namespace
}  // namespace polis
