#pragma once
// Weather states and what each does to the atmosphere and the surfaces.
#include <optional>
#include <string>
#include <string_view>

namespace polis {

enum class WeatherState { Sunny, PartlyCloudy, Overcast, Rain, Fog, Snow };

// "sunny", "cloudy" (partly cloudy), "overcast", "rain", "fog", "snow".
const char* weatherName(WeatherState state);
// The names above, plus "partly-cloudy"; std::nullopt for anything else.
std::optional<WeatherState> parseWeatherState(std::string_view name);
// WMO 4677 present-weather codes as Open-Meteo reports them (0 clear .. 99 thunderstorm with
// hail); std::nullopt for codes outside the table.
std::optional<WeatherState> weatherFromWmoCode(int code);

// What a weather service reported. Absent fields are std::nullopt.
struct WeatherReport {
  int wmo_code = 0;
  std::optional<float> cloud_cover;       // 0..1
  std::optional<float> precipitation_mm;  // in the last interval (Open-Meteo: 15 min)
  std::optional<float> visibility_m;
  std::optional<float> snow_depth_m;  // lying snow, whatever the weather now
};

// Parameters the sky, the lighting and the weather passes read.
struct Weather {
  WeatherState state = WeatherState::Sunny;
  float cloud_cover = 0;      // 0..1: share of the sky under cloud, drawn by the sky pass
  float sun_visibility = 1;   // share of direct sunlight (and moonlight) through the cloud
  float turbidity = 2.5f;     // Preetham: 2 very clear .. 10 hazy
  float haze_per_metre = 1.2e-4f;  // extinction: fog ~3.9 / visibility (Koschmieder)
  float wetness = 0;          // 0 dry .. 1 soaked: darker albedo, stronger specular, puddles
  float rain_intensity = 0;   // 0..1: density of rain streaks
  float snow_intensity = 0;   // 0..1: density of snowflakes
  float snow_cover = 0;       // 0..1: snow lying on ground and roofs (whitens upward faces)
};

// The typical look of each state.
Weather weatherFor(WeatherState state);
// The state from the code, refined by the reported cloud cover, precipitation and visibility.
// A code outside the WMO table counts as sunny.
Weather weatherFor(const WeatherReport& report);

}  // namespace polis
