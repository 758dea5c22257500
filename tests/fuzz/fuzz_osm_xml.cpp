// The OSM importer on arbitrary XML: imports what it can or throws OsmImportError for an unusable
// file; anything else (a crash, another exception) is a bug.
#include "fuzz_temp_file.hpp"
#include "importers/osm_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = fuzzInputFile(data, size, ".osm");
  polis::Diagnostics diagnostics;
  try {
    polis::importOsm(file, {}, diagnostics);
  } catch (const polis::OsmImportError&) {
  }
  return 0;
}
