// Catalogue yaw_deg and the turn it gives placed models: a street lamp's arm must reach out
// over the road, whichever model draws it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <numbers>

#include "city/furniture_catalogue.hpp"
#include "city/furniture_mesh.hpp"
#include "city/street_furniture.hpp"
#include "importers/gltf_model.hpp"

namespace polis {
namespace {

const std::filesystem::path kSource(POLIS_SOURCE_DIR);
constexpr auto kLamp = static_cast<std::size_t>(FurnitureKind::StreetLamp);

FurnitureCatalogue parse(const std::string& text, Diagnostics& diagnostics) {
  return parseFurnitureCatalogue(text, "test.toml", diagnostics);
}

TEST(FurnitureCatalogueYaw, ReadsDegrees) {
  Diagnostics diagnostics;
  const FurnitureCatalogue c =
      parse("[street_lamp]\nyaw_deg = 90\n[bench]\nyaw_deg = -45.5\n[bollard]\nheight = 1.2\n",
            diagnostics);
  EXPECT_EQ(diagnostics.count(), 0u);
  EXPECT_FLOAT_EQ(c.styles[kLamp].yaw_deg, 90);
  EXPECT_FLOAT_EQ(c.styles[static_cast<std::size_t>(FurnitureKind::Bench)].yaw_deg, -45.5f);
  EXPECT_FLOAT_EQ(c.styles[static_cast<std::size_t>(FurnitureKind::Bollard)].yaw_deg, 0);
}

TEST(FurnitureCatalogueYaw, BadValuesWarnAndKeepTheDefault) {
  for (const char* bad : {"\"ninety\"", "720", "-400", "nan", "[90]", "true"}) {
    Diagnostics diagnostics;
    const FurnitureCatalogue c =
        parse(std::string("[street_lamp]\nheight = 7.0\nyaw_deg = ") + bad + "\n", diagnostics);
    ASSERT_EQ(diagnostics.count(), 1u) << bad;
    EXPECT_EQ(diagnostics.all()[0].kind, "bad-catalogue") << bad;
    EXPECT_NE(diagnostics.all()[0].where.find("street_lamp"), std::string::npos);
    EXPECT_FLOAT_EQ(c.styles[kLamp].yaw_deg, 0) << bad;
    EXPECT_FLOAT_EQ(c.styles[kLamp].height_m, defaultFurnitureStyles()[kLamp].height_m) << bad;
  }
}

TEST(FurnitureCatalogueYaw, TurnsAFreeModelByItsYaw) {
  FurnitureStyles styles = defaultFurnitureStyles();
  const auto bollard = static_cast<std::size_t>(FurnitureKind::Bollard);
  styles[bollard].yaw_deg = 90;
  const auto placed =
      placeFurniture({{.position = {3, 4}, .kind = FurnitureKind::Bollard}}, {}, {}, styles, {});
  ASSERT_EQ(placed.size(), 1u);
  EXPECT_NEAR(placed[0].rotation_rad, std::numbers::pi / 2, 1e-6);
}

// Where the arm points, seen from above, in the normalised model: from the pole's foot to the
// centroid of the top tenth of the vertices.
glm::dvec2 armDirection(const std::vector<glm::vec3>& positions) {
  glm::dvec2 foot(0), top(0);
  int feet = 0, tops = 0;
  for (const glm::vec3& p : positions) {
    if (p.z < 0.1f) foot += glm::dvec2(p.x, p.y), ++feet;
    if (p.z > 0.9f) top += glm::dvec2(p.x, p.y), ++tops;
  }
  EXPECT_GT(feet, 0);
  EXPECT_GT(tops, 0);
  return glm::normalize(top / double(tops) - foot / double(feet));
}

glm::dvec2 turned(glm::dvec2 v, float r) {
  return {v.x * std::cos(r) - v.y * std::sin(r), v.x * std::sin(r) + v.y * std::cos(r)};
}

// A lamp 6 m north of an east-west street: its arm must point south, over the road.
float placedLampRotation(const FurnitureStyles& styles) {
  const std::vector<StreetNode> nodes = {{.osm_id = 1, .position = {-50, 0}},
                                         {.osm_id = 2, .position = {50, 0}}};
  StreetWay way;
  way.nodes = {0, 1};
  way.road_class = RoadClass::Residential;
  const auto placed = placeFurniture({{.position = {7, 6}, .kind = FurnitureKind::StreetLamp}},
                                     {way}, nodes, styles, {});
  EXPECT_EQ(placed.size(), 1u);
  return placed.at(0).rotation_rad;
}

FurnitureCatalogue repositoryCatalogue() {
  Diagnostics diagnostics;
  FurnitureCatalogue c =
      loadFurnitureCatalogue(kSource / "assets/furniture/catalogue.toml", diagnostics);
  EXPECT_EQ(diagnostics.count(), 0u);
  return c;
}

TEST(FurnitureLampArm, CatalogueModelReachesOverTheRoad) {
  const FurnitureCatalogue catalogue = repositoryCatalogue();
  const std::filesystem::path file = kSource / "../shared/data" / catalogue.models[kLamp];
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no " << file;
  Diagnostics diagnostics;
  std::optional<ModelMesh> mesh = loadGltfModel(file, diagnostics);
  ASSERT_TRUE(mesh);
  normalizeModelUpright(*mesh);
  const glm::dvec2 arm = armDirection(mesh->positions);
  const glm::dvec2 world = turned(arm, placedLampRotation(catalogue.styles));
  EXPECT_GT(glm::dot(world, glm::dvec2(0, -1)), 0.95) << "arm " << world.x << ", " << world.y;
}

// The built-in lamp stands in without the catalogue's yaw (scene/furniture_models.hpp).
TEST(FurnitureLampArm, BuiltInLampReachesOverTheRoad) {
  const PropMesh lamp = buildFurnitureMesh(FurnitureKind::StreetLamp);
  std::vector<glm::vec3> positions;
  for (const CityVertex& v : lamp.vertices) positions.push_back(v.position);
  FurnitureStyles styles = repositoryCatalogue().styles;
  styles[kLamp].yaw_deg = 0;
  const glm::dvec2 world = turned(armDirection(positions), placedLampRotation(styles));
  EXPECT_GT(glm::dot(world, glm::dvec2(0, -1)), 0.95) << "arm " << world.x << ", " << world.y;
}

}  // namespace
}  // namespace polis
