#pragma once
// The default daylight look, in linear RGB. One place, so images and the fly viewer agree.
#include <glm/vec3.hpp>

namespace polis {

// Clear colour of the colour target: a clear midday sky. Also the haze colour, so that distant
// geometry (and the ground's far edge) fades into the sky without a seam.
inline constexpr glm::vec3 kSkyColour{0.36f, 0.56f, 0.86f};
// Sun irradiance: warm white, bright enough that a 0.6 albedo facing the sun nearly saturates.
inline constexpr glm::vec3 kSunColour{1.20f, 1.12f, 1.00f};
// Hemisphere ambient: bluish sky light from above, brownish bounce from the ground.
inline constexpr glm::vec3 kAmbientSky{0.30f, 0.36f, 0.46f};
inline constexpr glm::vec3 kAmbientGround{0.16f, 0.13f, 0.10f};
// Haze extinction per metre: 11 % at 1 km, a city-scale atmosphere without hiding streets.
inline constexpr float kHazePerMetre = 1.2e-4f;
// Ground albedo: neutral grey-green between asphalt and grass.
inline constexpr glm::vec3 kGroundAlbedo{0.20f, 0.23f, 0.18f};

}  // namespace polis
