#pragma once
// The per-wall attributes that grammars test by name, declared once. Each line makes
//   - the FacadeAttributes member (C++ type and default),
//   - the grammar's attribute name and, where values have names, the names on the other side
//     of == and != (`class == retail`),
//   - the packing into gpu::FacadeInstance::ids (component 2 = z, 3 = w; shift and bits: every
//     value must fit), which scene/city_inputs writes,
//   - the FacadeQuery field and the accessor fgWall_<member>(ids) of the composed facade
//     shaders (grammar/glsl_codegen), and the CPU evaluator's value,
//   - one u32 field of every facade record in tile files (city/tile_file).
// What sets the value from OSM is city/wall_attributes. CONTRIBUTING.md: "How to add a tag
// grammars can read".
//
//   X(Enumerator, member, type, default, "grammar name", ids component, shift, bits,
//     number of values, value of a name or nullptr, "what a value is, for messages")
#define POLIS_WALL_ATTRIBUTES(X)                                                              \
  X(Class, building_class, BuildingClass, BuildingClass::Other, "class", 2, 0, 8,              \
    kBuildingClassCount, buildingClassValue, "building class")                                \
  X(Shop, shop_kind, uint32_t, 0u, "shop", 2, 16, 8, 256, shopKindValue, "shop kind")          \
  X(Material, material, WallMaterial, WallMaterial::Unknown, "material", 2, 8, 8,              \
    kWallMaterialCount, wallMaterialValue, "wall material")                                   \
  X(Heritage, heritage, uint32_t, 0u, "heritage", 2, 24, 1, 2, nullptr, "heritage flag")
