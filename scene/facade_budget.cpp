#include "scene/facade_budget.hpp"

#include <algorithm>
#include <set>

#include "grammar/evaluator.hpp"
#include "importers/facade_assets.hpp"
#include "shaders/shared/facade_layout.h"

namespace polis {

FacadeBudget measureFacadeBudget(const CityMesh& mesh, const grammar::Library& library,
                                 const std::filesystem::path& asset_catalogue,
                                 uint32_t sample_walls) {
  FacadeBudget budget;
  budget.walls = mesh.facades.size();
  budget.grammar_bytes = budget.walls * sizeof(gpu::FacadeInstance);
  if (mesh.facades.empty() || library.grammars.empty()) return budget;

  Diagnostics ignored;
  const FacadeAssetLibrary assets = loadFacadeAssets(asset_catalogue, ignored);
  // Bytes of one explicit copy of each library asset: 28-byte vertices (position, normal,
  // material) and 32-bit indices, as the instanced path stores them once.
  std::vector<uint64_t> asset_bytes(library.assets.size() + 1, 0);
  for (std::size_t a = 0; a < library.assets.size(); ++a)
    if (const FacadeAsset* asset = assets.find(library.assets[a])) {
      asset_bytes[a + 1] = asset->mesh.vertices.size() * 28 + asset->mesh.indices.size() * 4;
      budget.asset_library_bytes += asset_bytes[a + 1];
    }

  const std::size_t step = std::max<std::size_t>(1, mesh.facades.size() / sample_walls);
  double cells = 0, bytes = 0;
  constexpr float kGridM = 0.2f;
  for (std::size_t f = 0; f < mesh.facades.size(); f += step) {
    const FacadeFrame& frame = mesh.facades[f];
    const uint32_t g = frame.grammar ? frame.grammar - 1
                                     : library.grammarForClass(frame.attributes.building_class);
    std::set<uint32_t> seen;
    for (float v = kGridM * 0.5f; v < frame.height_m; v += kGridM)
      for (float u = kGridM * 0.5f; u < frame.width_m; u += kGridM) {
        const grammar::EvalResult e = grammar::evaluate(library, g, frame.attributes, u, v);
        const uint32_t asset = library.terminals[e.terminal].asset;
        if (asset == 0 || !seen.insert(e.cell_key).second) continue;
        cells += 1;
        bytes += double(asset_bytes[std::min<std::size_t>(asset, asset_bytes.size() - 1)]);
      }
    ++budget.sampled_walls;
  }
  const double scale = double(budget.walls) / double(budget.sampled_walls);
  budget.asset_cells = cells * scale;
  budget.explicit_bytes = bytes * scale;
  return budget;
}

}  // namespace polis
