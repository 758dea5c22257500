#include "apps/image_output.hpp"
#include "support/atomic_file.hpp"

#include <algorithm>
#include <cmath>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <stb/stb_easy_font.h>

namespace polis {

namespace {

struct Canvas {
  std::vector<uint8_t>& rgba;
  int width, height;

  void blend(int x, int y, const uint8_t colour[3], float alpha) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    uint8_t* p = &rgba[(static_cast<size_t>(y) * width + x) * 4];
    for (int c = 0; c < 3; ++c) p[c] = static_cast<uint8_t>(p[c] * (1 - alpha) + colour[c] * alpha);
  }
  void fill(int x0, int y0, int x1, int y1, const uint8_t colour[3], float alpha) {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) blend(x, y, colour, alpha);
  }
};

// stb_easy_font emits axis-aligned quads (4 vertices of 16 bytes: x, y, z, rgba).
void drawText(Canvas& canvas, const std::string& text, int x, int y, int scale, const uint8_t ink[3]) {
  std::vector<float> quads(text.size() * 270);
  unsigned char colour[4] = {255, 255, 255, 255};
  const int n = stb_easy_font_print(0, 0, const_cast<char*>(text.c_str()), colour, quads.data(),
                                    static_cast<int>(quads.size() * sizeof(float)));
  for (int q = 0; q < n; ++q) {
    const float* v = &quads[q * 16];
    const float qx0 = std::min(v[0], v[8]), qx1 = std::max(v[0], v[8]);
    const float qy0 = std::min(v[1], v[9]), qy1 = std::max(v[1], v[9]);
    canvas.fill(x + static_cast<int>(qx0 * scale), y + static_cast<int>(qy0 * scale),
                x + static_cast<int>(qx1 * scale), y + static_cast<int>(qy1 * scale), ink, 1.0f);
  }
}

void drawCopyrightSign(Canvas& canvas, int x, int y, int scale, const uint8_t ink[3]) {
  // A ring around a small "c", sized to the font's cap height (about 7 units).
  const float r = 4.2f * scale, cx = x + 3.5f * scale, cy = y + 3.5f * scale;
  for (int py = static_cast<int>(cy - r - 1); py <= cy + r + 1; ++py)
    for (int px = static_cast<int>(cx - r - 1); px <= cx + r + 1; ++px) {
      const float d = std::hypot(px + 0.5f - cx, py + 0.5f - cy);
      if (std::abs(d - r) < 0.5f * scale + 0.25f) canvas.blend(px, py, ink, 1.0f);
    }
  drawText(canvas, "c", static_cast<int>(cx - 2.5f * scale), static_cast<int>(cy - 4.5f * scale),
           scale, ink);
}

}  // namespace

void stampAttribution(std::vector<uint8_t>& rgba, uint32_t width, uint32_t height,
                      const std::string& text) {
  if (width < 64 || height < 32) return;
  std::string body = text;
  const std::string sign = "\xC2\xA9";
  const bool has_sign = body.rfind(sign, 0) == 0;
  if (has_sign) body = body.substr(sign.size());
  while (!body.empty() && body.front() == ' ') body.erase(body.begin());

  const int scale = std::max(1, static_cast<int>(height) / 360);
  const int sign_w = has_sign ? 11 * scale : 0;
  const int text_w = stb_easy_font_width(const_cast<char*>(body.c_str())) * scale + sign_w;
  const int text_h = 10 * scale;
  const int pad = 3 * scale;
  const int x0 = static_cast<int>(width) - text_w - 2 * pad;
  const int y0 = static_cast<int>(height) - text_h - 2 * pad;

  Canvas canvas{rgba, static_cast<int>(width), static_cast<int>(height)};
  const uint8_t backing[3] = {255, 255, 255};
  const uint8_t ink[3] = {30, 30, 30};
  canvas.fill(x0, y0, static_cast<int>(width), static_cast<int>(height), backing, 0.7f);
  if (has_sign) drawCopyrightSign(canvas, x0 + pad, y0 + pad + scale, scale, ink);
  drawText(canvas, body, x0 + pad + sign_w, y0 + pad + scale, scale, ink);
}

bool writePng(const std::filesystem::path& file, const std::vector<uint8_t>& rgba, uint32_t width,
              uint32_t height, const std::string& copyright, std::string& error) {
  // Encoded in memory, then written aside and renamed: the PNG writer does not notice a write
  // that fails half-way (a full disk), so it never writes the file itself.
  std::vector<unsigned char> encoded;
  OIIO::Filesystem::IOVecOutput memory(encoded);
  auto out = OIIO::ImageOutput::create(file.string());
  if (!out) {
    error = "cannot create an image writer for " + file.string() + ": " + OIIO::geterror();
    return false;
  }
  OIIO::ImageSpec spec(static_cast<int>(width), static_cast<int>(height), 4, OIIO::TypeDesc::UINT8);
  if (!copyright.empty()) spec.attribute("Copyright", copyright);
  spec.attribute("Software", "Polis");
  spec.attribute("oiio:ColorSpace", "sRGB");
  out->set_ioproxy(&memory);
  if (!out->open(file.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, rgba.data()) ||
      !out->close()) {
    error = "cannot encode " + file.string() + ": " + out->geterror();
    return false;
  }
  error = writeFileAtomically(file, std::span<const uint8_t>(encoded.data(), encoded.size()));
  return error.empty();
}

}  // namespace polis
