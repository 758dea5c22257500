// A SUMO network's <location>: the UTM zone, hemisphere and offset netconvert wrote, and clear
// refusals of anything else (the fuzz target's finding, a zone of thirty digits, included).
#include <gtest/gtest.h>

#include "traffic/net_projection.hpp"

namespace polis {
namespace {

TEST(NetLocation, ReadsUtmZoneHemisphereAndOffset) {
  std::string error;
  const auto north = parseNetLocation(
      "<location netOffset=\"-714864.08,-5542852.39\" convBoundary=\"0.00,0.00,240.32,180.04\" "
      "projParameter=\"+proj=utm +zone=31 +ellps=WGS84 +datum=WGS84 +units=m +no_defs\"",
      error);
  ASSERT_TRUE(north) << error;
  EXPECT_EQ(north->utm_zone, 31);
  EXPECT_TRUE(north->north);
  EXPECT_DOUBLE_EQ(north->net_offset.x, -714864.08);
  EXPECT_DOUBLE_EQ(north->boundary_max.x, 240.32);
  const auto south = parseNetLocation("<location netOffset=\"1,2\" projParameter=\"+proj=utm +zone=33 +south\"", error);
  ASSERT_TRUE(south) << error;
  EXPECT_FALSE(south->north);
}

TEST(NetLocation, RefusesWhatIsNotAUtmNetWithAReason) {
  for (const char* element : {
           "<location netOffset=\"0,0\" projParameter=\"!\"",                               // no projection
           "<location netOffset=\"0,0\" projParameter=\"+proj=utmm +zone=31\"",              // not utm
           "<location netOffset=\"0,0\" projParameter=\"+proj=utm +zone=300222222222222222222222222222\"",
           "<location netOffset=\"0,0\" projParameter=\"+proj=utm +zone=0\"",
           "<location netOffset=\"x,y\" projParameter=\"+proj=utm +zone=31\"",
           "<location projParameter=\"+proj=utm +zone=31\""}) {
    std::string error;
    EXPECT_FALSE(parseNetLocation(element, error)) << element;
    EXPECT_FALSE(error.empty()) << element;
  }
}

}  // namespace
}  // namespace polis
