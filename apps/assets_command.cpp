#include "apps/assets_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "apps/asset_preview.hpp"
#include "apps/commands.hpp"
#include "apps/image_output.hpp"
#include "city/facade_asset_generator.hpp"
#include "city/furniture_assets.hpp"
#include "city/shop_icon_atlas.hpp"
#include "support/atomic_file.hpp"

namespace polis {
namespace {

int writeFiles(const std::filesystem::path& folder, const std::vector<GeneratedAssetFile>& files) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  std::size_t written = 0;
  for (const GeneratedAssetFile& file : files) {
    if (const std::string error = writeFileAtomically(folder / file.name, file.text); !error.empty()) {
      std::fprintf(stderr, "error: %s\n", error.c_str());
      return kExitUnusable;
    }
    ++written;
  }
  std::printf("%zu files written to %s\n", written, folder.string().c_str());
  return kExitOk;
}

int writeImage(const std::filesystem::path& file, const std::vector<uint8_t>& rgba, uint32_t width,
               uint32_t height) {
  std::error_code ec;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
  std::string error;
  if (!writePng(file, rgba, width, height, "", error)) {
    std::fprintf(stderr, "error: %s\n", error.c_str());
    return kExitUnusable;
  }
  std::printf("%ux%u written to %s\n", width, height, file.string().c_str());
  return kExitOk;
}

int writeIcons(const std::filesystem::path& file, uint32_t cell_px) {
  const IconAtlas atlas = makeShopIconAtlas(cell_px);
  return writeImage(file, atlas.rgba, atlas.width, atlas.height);
}

int writePreview(const std::filesystem::path& catalogue, const std::filesystem::path& file,
                 uint32_t tile_px) {
  Diagnostics diagnostics;
  const FacadeAssetLibrary library = loadFacadeAssets(catalogue, diagnostics);
  diagnostics.print(stderr);
  if (library.assets.empty()) {
    std::fprintf(stderr, "error: no asset could be loaded from %s\n", catalogue.string().c_str());
    return kExitUnusable;
  }
  const PreviewImage image = renderAssetPreview(library, tile_px);
  const int code = writeImage(file, image.rgba, image.width, image.height);
  return code == kExitOk && diagnostics.count() > 0 ? kExitWarnings : code;
}

}  // namespace

bool AssetsCommand::parsed() const {
  return (facades && facades->parsed()) || (furniture && furniture->parsed()) ||
         (icons && icons->parsed()) || (preview && preview->parsed());
}

int AssetsCommand::run() const {
  if (facades && facades->parsed()) return writeFiles(facades_out, generateFacadeAssetFiles());
  if (furniture && furniture->parsed())
    return writeFiles(furniture_out, generateFurnitureAssetFiles());
  if (icons && icons->parsed()) return writeIcons(icons_out, icon_cell_px);
  if (preview && preview->parsed())
    return writePreview(preview_catalogue, preview_out, preview_tile_px);
  return kExitUnusable;
}

void addAssetsCommand(CLI::App& app, AssetsCommand& cmd) {
  auto* a = app.add_subcommand(
      "assets", "Generated assets: facade detail meshes, furniture models, shop sign icons");
  a->require_subcommand(1);
  cmd.facades =
      a->add_subcommand("facades", "Write the facade detail assets (glTF) and their catalogue");
  cmd.facades->add_option("--out", cmd.facades_out, "Folder to write into")->capture_default_str();
  cmd.furniture = a->add_subcommand(
      "furniture", "Write the street furniture models Polis authors (glTF, one per kind)");
  cmd.furniture->add_option("--out", cmd.furniture_out, "Folder to write into")
      ->capture_default_str();
  cmd.icons = a->add_subcommand("icons", "Write the shop sign icon atlas as PNG");
  cmd.icons->add_option("--out", cmd.icons_out, "PNG file")->capture_default_str();
  cmd.icons->add_option("--cell-px", cmd.icon_cell_px, "Pixels per icon cell")
      ->capture_default_str()
      ->check(CLI::Range(16, 1024));
  cmd.preview = a->add_subcommand("preview", "Draw a catalogue's facade assets into a PNG (CPU)");
  cmd.preview->add_option("--catalogue", cmd.preview_catalogue, "catalogue.toml")
      ->capture_default_str();
  cmd.preview->add_option("--out", cmd.preview_out, "PNG file")->capture_default_str();
  cmd.preview->add_option("--tile-px", cmd.preview_tile_px, "Pixels per asset tile")
      ->capture_default_str()
      ->check(CLI::Range(64, 2048));
}

}  // namespace polis
