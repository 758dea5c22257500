// The OSM importer on arbitrary PBF bytes (libosmium's PBF reader, then our handlers): imports
// what it can or throws OsmImportError for an unusable file; anything else is a bug.
#include "fuzz_temp_file.hpp"
#include "importers/osm_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = fuzzInputFile(data, size, ".osm.pbf");
  polis::Diagnostics diagnostics;
  try {
    polis::importOsm(file, {}, diagnostics);
  } catch (const polis::OsmImportError&) {
  }
  return 0;
}
