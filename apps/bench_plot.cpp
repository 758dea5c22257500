#include "apps/bench_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <stb/stb_easy_font.h>

#include "apps/image_output.hpp"

namespace polis {
namespace {

struct Rgb {
  uint8_t r, g, b;
};

// Distinct, print-safe colours for passes and reference lines.
constexpr Rgb kStackColours[] = {{78, 121, 167}, {242, 142, 43}, {89, 161, 79}, {176, 122, 161},
                                 {237, 201, 72}, {118, 183, 178}, {255, 157, 167}, {156, 117, 95}};
constexpr Rgb kLineColours[] = {{200, 30, 30}, {20, 20, 20}, {120, 60, 200}, {0, 140, 140}};

struct Canvas {
  std::vector<uint8_t> rgba;
  int width, height;
  void put(int x, int y, Rgb c) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    uint8_t* p = &rgba[(std::size_t(y) * width + x) * 4];
    p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 255;
  }
  void fill(int x0, int y0, int x1, int y1, Rgb c) {
    for (int y = std::max(y0, 0); y < std::min(y1, height); ++y)
      for (int x = std::max(x0, 0); x < std::min(x1, width); ++x) put(x, y, c);
  }
  void line(double x0, double y0, double x1, double y1, Rgb c) {
    const int steps = int(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1;
    for (int i = 0; i <= steps; ++i) {
      const double t = double(i) / steps;
      const int x = int(std::lround(x0 + (x1 - x0) * t)), y = int(std::lround(y0 + (y1 - y0) * t));
      fill(x, y, x + 2, y + 2, c);
    }
  }
  void text(const std::string& s, int x, int y, Rgb c) {
    std::vector<float> quads(s.size() * 270 + 64);
    unsigned char colour[4] = {255, 255, 255, 255};
    const int n = stb_easy_font_print(0, 0, const_cast<char*>(s.c_str()), colour, quads.data(),
                                      int(quads.size() * sizeof(float)));
    for (int q = 0; q < n; ++q) {
      const float* v = &quads[q * 16];
      fill(x + int(std::min(v[0], v[8])), y + int(std::min(v[1], v[9])),
           x + int(std::max(v[0], v[8])), y + int(std::max(v[1], v[9])), c);
    }
  }
};

std::string millis(double ms) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, ms >= 100 ? "%.0f ms" : "%.1f ms", ms);
  return buffer;
}

}  // namespace

bool writeFramePlot(const std::filesystem::path& file, const FramePlot& plot, uint32_t width,
                    uint32_t height, std::string& error) {
  Canvas canvas{std::vector<uint8_t>(std::size_t(width) * height * 4, 255), int(width), int(height)};
  const int left = 70, right = int(width) - 170, top = 30, bottom = int(height) - 40;
  std::size_t frames = 0;
  double max_ms = 0;
  std::vector<double> stack_top;
  for (const PlotSeries& s : plot.stacked) {
    frames = std::max(frames, s.values.size());
    stack_top.resize(frames, 0.0);
    for (std::size_t i = 0; i < s.values.size(); ++i) stack_top[i] += std::max(s.values[i], 0.0);
  }
  for (double v : stack_top) max_ms = std::max(max_ms, v);
  for (const PlotSeries& s : plot.lines) {
    frames = std::max(frames, s.values.size());
    for (double v : s.values) max_ms = std::max(max_ms, v);
  }
  if (frames == 0 || max_ms <= 0) max_ms = 1;
  max_ms *= 1.08;
  const auto px = [&](double frame) {
    return left + (frames > 1 ? frame / double(frames - 1) : 0.5) * (right - left);
  };
  const auto py = [&](double ms) { return bottom - ms / max_ms * (bottom - top); };

  // Grid and axis labels.
  for (int k = 0; k <= 4; ++k) {
    const double ms = max_ms / 1.08 * k / 4;
    const int y = int(py(ms));
    canvas.fill(left, y, right, y + 1, {225, 225, 225});
    canvas.text(millis(ms), 8, y - 4, {80, 80, 80});
  }
  canvas.fill(left, top, left + 1, bottom, {60, 60, 60});
  canvas.fill(left, bottom, right, bottom + 1, {60, 60, 60});
  canvas.text("frame along the path", (left + right) / 2 - 50, bottom + 14, {60, 60, 60});
  canvas.text(plot.title, left, 10, {20, 20, 20});

  // Stacked passes: one column per frame slice.
  std::vector<double> base(frames, 0.0);
  for (std::size_t s = 0; s < plot.stacked.size(); ++s) {
    const Rgb colour = kStackColours[s % std::size(kStackColours)];
    const PlotSeries& series = plot.stacked[s];
    for (int x = left + 1; x < right; ++x) {
      const double f = frames > 1 ? double(x - left) / (right - left) * (frames - 1) : 0;
      const std::size_t i = std::min(std::size_t(std::lround(f)), frames - 1);
      const double value = i < series.values.size() ? std::max(series.values[i], 0.0) : 0;
      canvas.fill(x, int(py(base[i] + value)), x + 1, int(py(base[i])), colour);
    }
    for (std::size_t i = 0; i < series.values.size(); ++i) base[i] += std::max(series.values[i], 0.0);
    canvas.fill(right + 12, top + 16 * int(s), right + 24, top + 16 * int(s) + 10, colour);
    canvas.text(series.name, right + 30, top + 16 * int(s), {20, 20, 20});
  }
  for (std::size_t l = 0; l < plot.lines.size(); ++l) {
    const Rgb colour = kLineColours[l % std::size(kLineColours)];
    const PlotSeries& series = plot.lines[l];
    for (std::size_t i = 1; i < series.values.size(); ++i)
      canvas.line(px(double(i - 1)), py(series.values[i - 1]), px(double(i)), py(series.values[i]), colour);
    const int y = top + 16 * int(plot.stacked.size() + l) + 8;
    canvas.fill(right + 12, y + 4, right + 24, y + 6, colour);
    canvas.text(series.name, right + 30, y, {20, 20, 20});
  }
  return writePng(file, canvas.rgba, width, height, "", error);
}

}  // namespace polis
