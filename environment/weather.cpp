#include "environment/weather.hpp"

#include <algorithm>

namespace polis {
namespace {

// Koschmieder: the distance at which contrast falls to 2 % is 3.912 / extinction.
float extinctionForVisibility(float visibility_m) { return 3.912f / std::max(visibility_m, 20.0f); }

}  // namespace

const char* weatherName(WeatherState state) {
  switch (state) {
    case WeatherState::Sunny: return "sunny";
    case WeatherState::PartlyCloudy: return "cloudy";
    case WeatherState::Overcast: return "overcast";
    case WeatherState::Rain: return "rain";
    case WeatherState::Fog: return "fog";
    case WeatherState::Snow: return "snow";
  }
  return "sunny";
}

std::optional<WeatherState> parseWeatherState(std::string_view name) {
  for (WeatherState s : {WeatherState::Sunny, WeatherState::PartlyCloudy, WeatherState::Overcast,
                         WeatherState::Rain, WeatherState::Fog, WeatherState::Snow})
    if (name == weatherName(s)) return s;
  if (name == "partly-cloudy") return WeatherState::PartlyCloudy;
  return std::nullopt;
}

std::optional<WeatherState> weatherFromWmoCode(int code) {
  switch (code) {
    case 0: case 1: return WeatherState::Sunny;        // clear, mainly clear
    case 2: return WeatherState::PartlyCloudy;
    case 3: return WeatherState::Overcast;
    case 45: case 48: return WeatherState::Fog;        // fog, depositing rime fog
    case 51: case 53: case 55: case 56: case 57:       // drizzle, freezing drizzle
    case 61: case 63: case 65: case 66: case 67:       // rain, freezing rain
    case 80: case 81: case 82:                         // rain showers
    case 95: case 96: case 99:                         // thunderstorm (with hail)
      return WeatherState::Rain;
    case 71: case 73: case 75: case 77: case 85: case 86:  // snow, grains, snow showers
      return WeatherState::Snow;
    default: return std::nullopt;
  }
}

Weather weatherFor(WeatherState state) {
  Weather w;
  w.state = state;
  switch (state) {
    case WeatherState::Sunny:
      break;
    case WeatherState::PartlyCloudy:
      w.cloud_cover = 0.45f;
      w.turbidity = 3.0f;
      break;
    case WeatherState::Overcast:
      w.cloud_cover = 1.0f;
      w.sun_visibility = 0.08f;
      w.turbidity = 4.0f;
      w.haze_per_metre = 2.5e-4f;
      break;
    case WeatherState::Rain:
      w.cloud_cover = 1.0f;
      w.sun_visibility = 0.03f;
      w.turbidity = 5.0f;
      w.haze_per_metre = extinctionForVisibility(6000.0f);
      w.wetness = 1.0f;
      w.rain_intensity = 0.6f;
      break;
    case WeatherState::Fog:
      w.cloud_cover = 0.8f;
      w.sun_visibility = 0.15f;
      w.turbidity = 8.0f;
      w.haze_per_metre = extinctionForVisibility(500.0f);
      w.wetness = 0.3f;
      break;
    case WeatherState::Snow:
      w.cloud_cover = 1.0f;
      w.sun_visibility = 0.05f;
      w.turbidity = 5.0f;
      w.haze_per_metre = extinctionForVisibility(3000.0f);
      w.wetness = 0.15f;  // slush in the gaps; the rest lies white
      w.snow_intensity = 0.6f;
      w.snow_cover = 0.85f;
      break;
  }
  return w;
}

Weather weatherFor(const WeatherReport& report) {
  Weather w = weatherFor(weatherFromWmoCode(report.wmo_code).value_or(WeatherState::Sunny));
  if (report.cloud_cover) {
    const float cover = std::clamp(*report.cloud_cover, 0.0f, 1.0f);
    // The code names the state; the cover says how much of the sky it fills. Rain, fog and snow
    // keep their heavy sky, whose cloud is rarely reported below overcast.
    if (w.state == WeatherState::Sunny || w.state == WeatherState::PartlyCloudy ||
        w.state == WeatherState::Overcast)
      w.cloud_cover = cover;
    if (w.state == WeatherState::Sunny || w.state == WeatherState::PartlyCloudy)
      w.sun_visibility = 1.0f - 0.6f * cover * cover;
  }
  if (report.precipitation_mm && *report.precipitation_mm > 0.0f) {
    // 15-minute sums: 0.1 mm light rain .. 2 mm a downpour.
    const float strength = std::clamp(*report.precipitation_mm / 2.0f, 0.1f, 1.0f);
    if (w.state == WeatherState::Rain) w.rain_intensity = 0.3f + 0.7f * strength;
    if (w.state == WeatherState::Snow) w.snow_intensity = 0.3f + 0.7f * strength;
    w.wetness = std::max(w.wetness, 0.6f + 0.4f * strength);
  }
  // Snow lies after it stopped falling, and a fresh fall may not have settled yet: the depth
  // decides when it is reported; about 5 cm hides the ground.
  if (report.snow_depth_m) w.snow_cover = std::clamp(*report.snow_depth_m / 0.05f, 0.0f, 1.0f);
  if (report.visibility_m && *report.visibility_m > 0.0f)
    w.haze_per_metre = std::max(1.2e-4f, extinctionForVisibility(*report.visibility_m));
  return w;
}

}  // namespace polis
