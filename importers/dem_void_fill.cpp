#include "importers/dem_void_fill.hpp"

#include <algorithm>
#include <array>
#include <cassert>

namespace polis {
namespace {

enum Direction { kLeft, kRight, kUp, kDown };

// Distances in cells to the nearest valid cell in each direction; 0 where there is none. Kept
// per void cell only: voids are usually a small fraction of a tile (a full SRTM1 tile has 13 M
// cells, and four distances per cell would cost 200 MB).
using Distances = std::array<int, 4>;

}  // namespace

std::size_t fillVoids(std::vector<float>& values, int width, int height,
                      std::vector<uint8_t>& is_void) {
  assert(width > 0 && height > 0);
  const std::size_t n = static_cast<std::size_t>(width) * height;
  assert(values.size() == n && is_void.size() == n);
  auto idx = [width](int col, int row) { return static_cast<std::size_t>(row) * width + col; };

  std::vector<std::size_t> voids;  // ascending, i.e. row-major order
  for (std::size_t i = 0; i < n; ++i)
    if (is_void[i]) voids.push_back(i);
  if (voids.empty() || voids.size() == n) return 0;

  std::size_t total = 0;
  std::vector<Distances> distances;
  std::vector<float> filled;
  while (!voids.empty()) {
    distances.assign(voids.size(), Distances{0, 0, 0, 0});
    auto slot = [&voids](std::size_t i) {
      return static_cast<std::size_t>(std::lower_bound(voids.begin(), voids.end(), i) -
                                      voids.begin());
    };
    // Row scans meet the voids in ascending order; column scans look their slot up.
    std::size_t k = 0;
    for (int row = 0; row < height; ++row) {
      int last = -1;
      for (int col = 0; col < width; ++col) {
        if (!is_void[idx(col, row)])
          last = col;
        else
          distances[k++][kLeft] = last < 0 ? 0 : col - last;
      }
      const std::size_t row_end = k;
      last = -1;
      for (int col = width - 1; col >= 0; --col) {
        if (!is_void[idx(col, row)])
          last = col;
        else
          distances[--k][kRight] = last < 0 ? 0 : last - col;
      }
      k = row_end;
    }
    for (int col = 0; col < width; ++col) {
      int last = -1;
      for (int row = 0; row < height; ++row) {
        if (!is_void[idx(col, row)])
          last = row;
        else
          distances[slot(idx(col, row))][kUp] = last < 0 ? 0 : row - last;
      }
      last = -1;
      for (int row = height - 1; row >= 0; --row) {
        if (!is_void[idx(col, row)])
          last = row;
        else
          distances[slot(idx(col, row))][kDown] = last < 0 ? 0 : last - row;
      }
    }

    // One pass reads only cells valid before it, so the result does not depend on scan order.
    filled.assign(voids.size(), 0.0f);
    std::vector<uint8_t> done(voids.size(), 0);
    std::size_t filled_now = 0;
    for (std::size_t v = 0; v < voids.size(); ++v) {
      const std::size_t i = voids[v];
      const Distances& d = distances[v];
      auto neighbour = [&](Direction dir) {
        const std::size_t w = static_cast<std::size_t>(width);
        switch (dir) {
          case kLeft:
            return values[i - d[kLeft]];
          case kRight:
            return values[i + d[kRight]];
          case kUp:
            return values[i - d[kUp] * w];
          case kDown:
            return values[i + d[kDown] * w];
        }
        return 0.0f;
      };
      double weighted = 0, weights = 0;
      auto add = [&](Direction dir) {
        const double w = 1.0 / d[dir];
        weighted += w * neighbour(dir);
        weights += w;
      };
      const bool row_pair = d[kLeft] && d[kRight];
      const bool col_pair = d[kUp] && d[kDown];
      if (row_pair) add(kLeft), add(kRight);
      if (col_pair) add(kUp), add(kDown);
      if (!row_pair && !col_pair)
        for (Direction dir : {kLeft, kRight, kUp, kDown})
          if (d[dir]) add(dir);
      if (weights == 0) continue;
      filled[v] = static_cast<float>(weighted / weights);
      done[v] = 1;
      ++filled_now;
    }
    if (filled_now == 0) break;  // unreachable while a valid cell exists; guards the loop

    std::vector<std::size_t> still_void;
    for (std::size_t v = 0; v < voids.size(); ++v) {
      if (!done[v]) {
        still_void.push_back(voids[v]);
        continue;
      }
      values[voids[v]] = filled[v];
      is_void[voids[v]] = 0;
    }
    voids.swap(still_void);
    total += filled_now;
  }
  return total;
}

}  // namespace polis
