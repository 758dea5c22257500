#include "engine/atmosphere_uniforms.hpp"

#include <algorithm>
#include <cmath>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include "engine/camera.hpp"
#include "engine/modules/ground_module.hpp"
#include "engine/scene_look.hpp"

namespace polis {
namespace {

constexpr float kDiscRadiusRad = 0.0094f;  // as environment/atmosphere.cpp draws them

glm::vec3 perez(float cos_theta, float gamma, float cos_gamma, const PreethamSky& sky) {
  glm::vec3 f;
  for (int c = 0; c < 3; ++c)
    f[c] = (1.0f + sky.perez[0][c] * std::exp(sky.perez[1][c] / std::max(cos_theta, 0.01f))) *
           (1.0f + sky.perez[2][c] * std::exp(sky.perez[3][c] * gamma) +
            sky.perez[4][c] * cos_gamma * cos_gamma);
  return f;
}

}  // namespace

AtmosphereLook frameAtmosphere(const Camera& camera, const AtmosphereState& state) {
  return computeAtmosphereLook(state, glm::vec3(cameraForward(camera)));
}

void applyAtmosphere(gpu::FrameUniforms& uniforms, const AtmosphereLook& look) {
  uniforms.sun_direction = glm::vec4(look.light_direction, 0.0f);
  uniforms.sun_colour = glm::vec4(look.light_colour, 0.0f);
  uniforms.sky_colour = glm::vec4(look.sky_ambient, 0.0f);
  uniforms.ground_colour = glm::vec4(look.ground_ambient, 0.0f);
  uniforms.haze_colour = glm::vec4(look.haze_colour, look.haze_per_metre);
  uniforms.weather = glm::vec4(look.weather.wetness, look.weather.snow_cover,
                               look.weather.snow_intensity, look.exposure);
}

gpu::SkyUniforms makeSkyUniforms(const AtmosphereLook& look, const glm::mat4& view_proj) {
  gpu::SkyUniforms u{};
  u.inverse_view_proj = glm::mat4(glm::inverse(glm::dmat4(view_proj)));
  const PreethamSky& sky = look.sky;
  for (int i = 0; i < 5; ++i) u.perez[i] = glm::vec4(sky.perez[i], 0.0f);
  const float cos_theta_s = std::clamp(sky.sun_direction.z, 0.0f, 1.0f);
  const glm::vec3 f0 = perez(1.0f, std::acos(cos_theta_s), cos_theta_s, sky);
  // zenith is (x, y, Y); the coefficients are ordered (Y, x, y).
  const glm::vec3 zenith_Yxy(sky.zenith.z, sky.zenith.x, sky.zenith.y);
  u.zenith_over_f0 = glm::vec4(zenith_Yxy / f0, look.day_sky_scale);
  u.model_sun = glm::vec4(sky.sun_direction, std::cos(kDiscRadiusRad));
  u.sun = glm::vec4(look.sun_direction, look.sun_elevation_deg);
  u.sun_disc = glm::vec4(look.sun_disc, 0.0f);
  u.moon = glm::vec4(look.moon_direction, look.moon_illuminated);
  u.moon_disc = glm::vec4(look.moon_disc, 0.0f);
  u.twilight_tint = glm::vec4(look.twilight_tint, 0.0f);
  u.night_sky = glm::vec4(look.night_sky, look.fog);
  u.cloud_lit = glm::vec4(look.cloud_lit, look.cloud_cover);
  u.cloud_dark = glm::vec4(look.cloud_dark, look.time_s);
  u.haze = glm::vec4(look.haze_colour, 0.0f);
  u.precipitation = glm::vec4(look.weather.rain_intensity, look.weather.snow_intensity, 0.0f,
                              look.weather.wetness);
  u.ground = glm::vec4(kGroundAlbedo, kGroundZ);
  return u;
}

}  // namespace polis
