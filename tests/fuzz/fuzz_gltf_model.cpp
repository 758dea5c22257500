// Tree and furniture models (importers/gltf_model, glTF and GLB through tinygltf): a mesh whose
// indices all name its vertices, or nullopt with a counted "bad-model" warning. The first byte
// picks the container of the rest: even, a .gltf text; odd, a .glb.
#include <cstdint>
#include <cstdlib>

#include "fuzz_temp_file.hpp"
#include "importers/gltf_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const auto file = fuzzInputFile(data + 1, size - 1, (data[0] & 1) ? ".glb" : ".gltf");
  polis::Diagnostics diagnostics;
  auto mesh = polis::loadGltfModel(file, diagnostics);
  if (!mesh) {
    if (diagnostics.count("bad-model") == 0) std::abort();  // refused without saying why
    return 0;
  }
  if (mesh->indices.empty() || mesh->indices.size() % 3 != 0) std::abort();
  for (uint32_t i : mesh->indices)
    if (i >= mesh->positions.size()) std::abort();
  if (mesh->normals.size() != mesh->positions.size() || mesh->colours.size() != mesh->positions.size())
    std::abort();
  polis::normalizeModelUpright(*mesh);
  return 0;
}
