// Facade asset glTF on arbitrary bytes: a mesh inside the cell, or a "bad-asset" warning.
#include <cstdlib>

#include "fuzz_temp_file.hpp"
#include "importers/facade_assets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = fuzzInputFile(data, size, ".gltf");
  polis::Diagnostics diagnostics;
  const auto mesh = polis::loadFacadeAssetGltf(file, diagnostics);
  if (!mesh && diagnostics.count("bad-asset") != 1) std::abort();
  if (mesh)
    for (uint32_t i : mesh->indices)
      if (i >= mesh->vertices.size()) std::abort();
  return 0;
}
