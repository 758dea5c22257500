#include "city/shop_icon_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <initializer_list>
#include <numbers>

namespace polis {
namespace {

using glm::vec2;

// --- Primitives (signed distance, negative inside) ---

float circle(vec2 p, vec2 c, float r) { return glm::length(p - c) - r; }

// A circle's outline `width` wide.
float ring(vec2 p, vec2 c, float r, float width) {
  return std::abs(glm::length(p - c) - r) - width / 2;
}

// Rectangle [lo, hi] with corners rounded by `radius`.
float box(vec2 p, vec2 lo, vec2 hi, float radius = 0) {
  const vec2 half = (hi - lo) / 2.0f - radius;
  const vec2 q = glm::abs(p - (lo + hi) / 2.0f) - half;
  return glm::length(glm::max(q, vec2(0))) + std::min(std::max(q.x, q.y), 0.0f) - radius;
}

// A stroke from a to b, `width` wide with round caps.
float segment(vec2 p, vec2 a, vec2 b, float width) {
  const vec2 pa = p - a, ba = b - a;
  const float h = std::clamp(glm::dot(pa, ba) / glm::dot(ba, ba), 0.0f, 1.0f);
  return glm::length(pa - ba * h) - width / 2;
}

float polyline(vec2 p, std::initializer_list<vec2> points, float width) {
  float d = 1e9f;
  for (auto it = points.begin(); it + 1 != points.end(); ++it)
    d = std::min(d, segment(p, *it, *(it + 1), width));
  return d;
}

// Simple polygon, either winding (Inigo Quilez's exact polygon distance).
float polygon(vec2 p, std::initializer_list<vec2> points) {
  const vec2* v = points.begin();
  const std::size_t n = points.size();
  float d = glm::dot(p - v[0], p - v[0]);
  float s = 1;
  for (std::size_t i = 0, j = n - 1; i < n; j = i, ++i) {
    const vec2 e = v[j] - v[i], w = p - v[i];
    const vec2 b = w - e * std::clamp(glm::dot(w, e) / glm::dot(e, e), 0.0f, 1.0f);
    d = std::min(d, glm::dot(b, b));
    const bool c1 = p.y >= v[i].y, c2 = p.y<v[j].y, c3 = e.x * w.y> e.y * w.x;
    if ((c1 && c2 && c3) || (!c1 && !c2 && !c3)) s = -s;
  }
  return s * std::sqrt(d);
}

// Ellipse with radii r turned by angle_deg (clockwise on screen), approximate distance: exact
// on the outline, which is all the coverage needs.
float ellipse(vec2 p, vec2 c, vec2 r, float angle_deg = 0) {
  const float a = angle_deg * std::numbers::pi_v<float> / 180;
  const vec2 d = p - c;
  const vec2 q(d.x * std::cos(a) + d.y * std::sin(a), -d.x * std::sin(a) + d.y * std::cos(a));
  const float k = glm::length(q / r);
  return k > 0 ? (k - 1) * std::min(r.x, r.y) : -std::min(r.x, r.y);
}

// Tapered stroke: width wa at a, wb at b (a quadrilateral).
float taper(vec2 p, vec2 a, vec2 b, float wa, float wb) {
  const vec2 n = glm::normalize(vec2(a.y - b.y, b.x - a.x));
  return polygon(p, {a + n * (wa / 2), a - n * (wa / 2), b - n * (wb / 2), b + n * (wb / 2)});
}

float unite(std::initializer_list<float> ds) { return std::min(ds); }
float cut(float d, float hole) { return std::max(d, -hole); }
float intersect(float a, float b) { return std::max(a, b); }

// --- Icons, y down ---

float bag(vec2 p) {
  const float body = box(p, {0.2f, 0.36f}, {0.8f, 0.88f}, 0.05f);
  const float handle = intersect(ring(p, {0.5f, 0.37f}, 0.16f, 0.06f), p.y - 0.37f);
  return cut(unite({body, handle}), box(p, {0.2f, 0.46f}, {0.8f, 0.485f}));
}

float bread(vec2 p) {
  const float loaf =
      unite({box(p, {0.1f, 0.46f}, {0.9f, 0.8f}, 0.1f), ellipse(p, {0.5f, 0.5f}, {0.38f, 0.27f})});
  float d = loaf;
  for (float x : {0.3f, 0.46f, 0.62f})
    d = cut(d, segment(p, {x, 0.46f}, {x + 0.09f, 0.31f}, 0.045f));
  return d;
}

float meat(vec2 p) {
  const float ham = ellipse(p, {0.4f, 0.4f}, {0.3f, 0.22f}, 45);
  const float bone = segment(p, {0.55f, 0.55f}, {0.76f, 0.76f}, 0.1f);
  const float knobs = unite({circle(p, {0.73f, 0.85f}, 0.075f), circle(p, {0.85f, 0.73f}, 0.075f)});
  return cut(unite({ham, bone, knobs}), segment(p, {0.3f, 0.28f}, {0.42f, 0.22f}, 0.04f));
}

float shirt(vec2 p) {
  const float body = polygon(p, {{0.36f, 0.16f},
                                 {0.14f, 0.26f},
                                 {0.08f, 0.44f},
                                 {0.2f, 0.52f},
                                 {0.27f, 0.45f},
                                 {0.27f, 0.88f},
                                 {0.73f, 0.88f},
                                 {0.73f, 0.45f},
                                 {0.8f, 0.52f},
                                 {0.92f, 0.44f},
                                 {0.86f, 0.26f},
                                 {0.64f, 0.16f}});
  return cut(body, circle(p, {0.5f, 0.13f}, 0.12f));
}

float shoe(vec2 p) {
  const float upper = polygon(p, {{0.12f, 0.22f},
                                  {0.36f, 0.26f},
                                  {0.54f, 0.46f},
                                  {0.8f, 0.54f},
                                  {0.9f, 0.64f},
                                  {0.9f, 0.76f},
                                  {0.1f, 0.76f},
                                  {0.1f, 0.3f}});
  const float toe = circle(p, {0.8f, 0.665f}, 0.1f);
  float d = cut(unite({upper, toe}), box(p, {0.05f, 0.655f}, {0.95f, 0.685f}));
  for (float t : {0.0f, 1.0f, 2.0f})
    d = cut(d, segment(p, {0.4f + 0.07f * t, 0.38f + 0.05f * t},
                       {0.46f + 0.07f * t, 0.33f + 0.05f * t}, 0.03f));
  return d;
}

float cart(vec2 p) {
  float basket = polygon(p, {{0.26f, 0.28f}, {0.9f, 0.28f}, {0.82f, 0.58f}, {0.34f, 0.58f}});
  for (float x : {0.43f, 0.57f, 0.71f})
    basket = cut(basket, segment(p, {x, 0.35f}, {x - 0.01f, 0.51f}, 0.04f));
  const float frame =
      polyline(p, {{0.08f, 0.18f}, {0.19f, 0.18f}, {0.33f, 0.67f}, {0.84f, 0.67f}}, 0.05f);
  return unite({basket, frame, circle(p, {0.4f, 0.81f}, 0.07f), circle(p, {0.76f, 0.81f}, 0.07f)});
}

float book(vec2 p) {
  float left = polygon(p, {{0.08f, 0.25f}, {0.46f, 0.31f}, {0.46f, 0.8f}, {0.08f, 0.74f}});
  float right = polygon(p, {{0.54f, 0.31f}, {0.92f, 0.25f}, {0.92f, 0.74f}, {0.54f, 0.8f}});
  for (float y : {0.4f, 0.51f, 0.62f}) {
    left = cut(left, segment(p, {0.15f, y}, {0.39f, y + 0.04f}, 0.03f));
    right = cut(right, segment(p, {0.61f, y + 0.04f}, {0.85f, y}, 0.03f));
  }
  return unite({left, right});
}

float jewelRing(vec2 p) {
  const float band = ring(p, {0.5f, 0.62f}, 0.22f, 0.065f);
  const float gem =
      polygon(p, {{0.35f, 0.3f}, {0.42f, 0.17f}, {0.58f, 0.17f}, {0.65f, 0.3f}, {0.5f, 0.45f}});
  return cut(unite({band, gem}), segment(p, {0.37f, 0.3f}, {0.63f, 0.3f}, 0.025f));
}

float glasses(vec2 p) {
  const float lenses =
      unite({ring(p, {0.29f, 0.57f}, 0.15f, 0.055f), ring(p, {0.71f, 0.57f}, 0.15f, 0.055f)});
  const float bridge = intersect(ring(p, {0.5f, 0.58f}, 0.08f, 0.045f), p.y - 0.54f);
  const float temples = unite({segment(p, {0.15f, 0.52f}, {0.11f, 0.34f}, 0.045f),
                               segment(p, {0.85f, 0.52f}, {0.89f, 0.34f}, 0.045f)});
  return unite({lenses, bridge, temples});
}

float scissors(vec2 p) {
  const float rings =
      unite({ring(p, {0.32f, 0.76f}, 0.1f, 0.05f), ring(p, {0.68f, 0.76f}, 0.1f, 0.05f)});
  const float blades = unite({taper(p, {0.38f, 0.68f}, {0.68f, 0.1f}, 0.085f, 0.02f),
                              taper(p, {0.62f, 0.68f}, {0.32f, 0.1f}, 0.085f, 0.02f)});
  return cut(unite({rings, blades}), circle(p, {0.5f, 0.447f}, 0.022f));
}

float flower(vec2 p) {
  const vec2 c(0.5f, 0.36f);
  float petals = 1e9f;
  for (int k = 0; k < 5; ++k) {
    const float a = (-90.0f + 72.0f * k) * std::numbers::pi_v<float> / 180;
    petals = std::min(petals, circle(p, c + 0.15f * vec2(std::cos(a), std::sin(a)), 0.1f));
  }
  const float head = unite({cut(petals, circle(p, c, 0.08f)), circle(p, c, 0.05f)});
  const float stem = segment(p, {0.5f, 0.52f}, {0.5f, 0.9f}, 0.05f);
  const float leaf = ellipse(p, {0.63f, 0.72f}, {0.13f, 0.05f}, -35);
  return unite({head, stem, leaf});
}

float medicalCross(vec2 p) {
  return unite({box(p, {0.37f, 0.13f}, {0.63f, 0.87f}, 0.04f),
                box(p, {0.13f, 0.37f}, {0.87f, 0.63f}, 0.04f)});
}

float plug(vec2 p) {
  const float body = box(p, {0.27f, 0.32f}, {0.73f, 0.62f}, 0.08f);
  const float prongs = unite({box(p, {0.36f, 0.1f}, {0.43f, 0.34f}, 0.015f),
                              box(p, {0.57f, 0.1f}, {0.64f, 0.34f}, 0.015f)});
  const float cable = unite({box(p, {0.42f, 0.6f}, {0.58f, 0.7f}, 0.02f),
                             segment(p, {0.5f, 0.68f}, {0.5f, 0.9f}, 0.07f)});
  return unite({body, prongs, cable});
}

float phone(vec2 p) {
  float d = box(p, {0.29f, 0.09f}, {0.71f, 0.91f}, 0.07f);
  d = cut(d, box(p, {0.34f, 0.19f}, {0.66f, 0.74f}, 0.01f));
  d = cut(d, circle(p, {0.5f, 0.825f}, 0.04f));
  return cut(d, segment(p, {0.45f, 0.14f}, {0.55f, 0.14f}, 0.022f));
}

float gift(vec2 p) {
  float d = unite({box(p, {0.12f, 0.34f}, {0.88f, 0.47f}, 0.02f),
                   box(p, {0.17f, 0.51f}, {0.83f, 0.88f}, 0.02f)});
  d = cut(d, box(p, {0.415f, 0.3f}, {0.445f, 0.9f}));
  d = cut(d, box(p, {0.555f, 0.3f}, {0.585f, 0.9f}));
  return unite(
      {d, ring(p, {0.39f, 0.24f}, 0.075f, 0.045f), ring(p, {0.61f, 0.24f}, 0.075f, 0.045f)});
}

float newspaper(vec2 p) {
  const float page = std::abs(box(p, {0.13f, 0.15f}, {0.87f, 0.85f}, 0.03f)) - 0.0125f;
  float d = unite({page, box(p, {0.22f, 0.25f}, {0.78f, 0.36f}, 0.01f),
                   box(p, {0.22f, 0.44f}, {0.46f, 0.62f}, 0.01f)});
  for (float y : {0.46f, 0.54f, 0.62f}) d = std::min(d, segment(p, {0.55f, y}, {0.78f, y}, 0.035f));
  for (float y : {0.7f, 0.77f}) d = std::min(d, segment(p, {0.22f, y}, {0.78f, y}, 0.035f));
  return d;
}

float bottle(vec2 p) {
  const float body = unite({box(p, {0.35f, 0.44f}, {0.65f, 0.9f}, 0.05f),
                            polygon(p, {{0.35f, 0.5f},
                                        {0.35f, 0.45f},
                                        {0.45f, 0.29f},
                                        {0.55f, 0.29f},
                                        {0.65f, 0.45f},
                                        {0.65f, 0.5f}}),
                            box(p, {0.45f, 0.12f}, {0.55f, 0.33f}, 0.02f),
                            box(p, {0.43f, 0.09f}, {0.57f, 0.14f}, 0.015f)});
  return cut(body, std::abs(box(p, {0.4f, 0.57f}, {0.6f, 0.76f}, 0.02f)) - 0.012f);
}

float bicycle(vec2 p) {
  const vec2 rear(0.25f, 0.64f), bracket(0.46f, 0.64f), seat(0.39f, 0.4f), head(0.67f, 0.4f),
      front(0.75f, 0.64f);
  const float wheels = unite({ring(p, rear, 0.155f, 0.045f), ring(p, front, 0.155f, 0.045f)});
  const float frame =
      unite({polyline(p, {rear, bracket, head, front}, 0.045f),
             polyline(p, {rear, seat, bracket}, 0.045f), segment(p, seat, head, 0.045f),
             segment(p, seat, {0.38f, 0.34f}, 0.04f), segment(p, head, {0.65f, 0.31f}, 0.04f)});
  return unite({wheels, frame, segment(p, {0.31f, 0.33f}, {0.45f, 0.33f}, 0.055f),
                segment(p, {0.65f, 0.31f}, {0.74f, 0.3f}, 0.045f)});
}

float chair(vec2 p) {
  const float back = cut(box(p, {0.24f, 0.1f}, {0.38f, 0.53f}, 0.03f),
                         box(p, {0.29f, 0.17f}, {0.33f, 0.45f}, 0.01f));
  return unite({back, box(p, {0.24f, 0.5f}, {0.76f, 0.59f}, 0.02f),
                box(p, {0.25f, 0.56f}, {0.33f, 0.89f}, 0.01f),
                box(p, {0.67f, 0.56f}, {0.75f, 0.89f}, 0.01f)});
}

float cup(vec2 p) {
  const float body = polygon(p, {{0.17f, 0.36f}, {0.71f, 0.36f}, {0.63f, 0.77f}, {0.25f, 0.77f}});
  const float handle = intersect(ring(p, {0.7f, 0.52f}, 0.1f, 0.05f), 0.66f - p.x);
  const float saucer = segment(p, {0.12f, 0.85f}, {0.76f, 0.85f}, 0.05f);
  const float steam = unite({polyline(p, {{0.37f, 0.1f}, {0.32f, 0.18f}, {0.37f, 0.27f}}, 0.035f),
                             polyline(p, {{0.53f, 0.1f}, {0.48f, 0.18f}, {0.53f, 0.27f}}, 0.035f)});
  return unite({body, handle, saucer, steam});
}

float cutlery(vec2 p) {
  float fork = unite({box(p, {0.23f, 0.09f}, {0.45f, 0.42f}, 0.04f),
                      polygon(p, {{0.23f, 0.36f}, {0.45f, 0.36f}, {0.37f, 0.54f}, {0.31f, 0.54f}}),
                      segment(p, {0.34f, 0.5f}, {0.34f, 0.9f}, 0.07f)});
  fork = cut(fork, box(p, {0.285f, 0.05f}, {0.315f, 0.3f}));
  fork = cut(fork, box(p, {0.365f, 0.05f}, {0.395f, 0.3f}));
  const float blade =
      polygon(p, {{0.59f, 0.54f}, {0.59f, 0.17f}, {0.66f, 0.09f}, {0.73f, 0.14f}, {0.73f, 0.54f}});
  return unite({fork, blade, segment(p, {0.66f, 0.52f}, {0.66f, 0.9f}, 0.08f)});
}

float wineGlass(vec2 p) {
  const float bowl = intersect(circle(p, {0.5f, 0.3f}, 0.23f), 0.13f - p.y);
  const float wine = intersect(bowl, 0.32f - p.y);
  return unite({std::abs(bowl) - 0.02f, wine, segment(p, {0.5f, 0.5f}, {0.5f, 0.82f}, 0.05f),
                box(p, {0.31f, 0.8f}, {0.69f, 0.87f}, 0.03f)});
}

float key(vec2 p) {
  const float bow = cut(circle(p, {0.26f, 0.5f}, 0.16f), circle(p, {0.235f, 0.5f}, 0.065f));
  return unite({bow, box(p, {0.38f, 0.455f}, {0.9f, 0.545f}, 0.01f),
                box(p, {0.7f, 0.5f}, {0.76f, 0.66f}, 0.01f),
                box(p, {0.82f, 0.5f}, {0.88f, 0.71f}, 0.01f)});
}

float bed(vec2 p) {
  return unite(
      {box(p, {0.08f, 0.3f}, {0.16f, 0.85f}, 0.02f), box(p, {0.08f, 0.57f}, {0.92f, 0.7f}, 0.02f),
       box(p, {0.84f, 0.66f}, {0.92f, 0.85f}, 0.01f), box(p, {0.19f, 0.45f}, {0.34f, 0.54f}, 0.03f),
       box(p, {0.37f, 0.41f}, {0.92f, 0.54f}, 0.04f), circle(p, {0.265f, 0.355f}, 0.065f)});
}

}  // namespace

float shopIconDistance(grammar::ShopIcon icon, glm::vec2 p) {
  using I = grammar::ShopIcon;
  switch (icon) {
    case I::Bag:
      return bag(p);
    case I::Bread:
      return bread(p);
    case I::Meat:
      return meat(p);
    case I::Shirt:
      return shirt(p);
    case I::Shoe:
      return shoe(p);
    case I::Cart:
      return cart(p);
    case I::Book:
      return book(p);
    case I::Ring:
      return jewelRing(p);
    case I::Glasses:
      return glasses(p);
    case I::Scissors:
      return scissors(p);
    case I::Flower:
      return flower(p);
    case I::Cross:
      return medicalCross(p);
    case I::Plug:
      return plug(p);
    case I::Phone:
      return phone(p);
    case I::Gift:
      return gift(p);
    case I::Newspaper:
      return newspaper(p);
    case I::Bottle:
      return bottle(p);
    case I::Bicycle:
      return bicycle(p);
    case I::Chair:
      return chair(p);
    case I::Cup:
      return cup(p);
    case I::Cutlery:
      return cutlery(p);
    case I::Glass:
      return wineGlass(p);
    case I::Key:
      return key(p);
    case I::Bed:
      return bed(p);
  }
  return 1e9f;  // an id past the enum: nothing drawn
}

}  // namespace polis
