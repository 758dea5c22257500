#pragma once
// `polis assets facades --out DIR`: writes the generated facade detail assets (one glTF per
// asset plus catalogue.toml; city/facade_asset_generator.hpp) into DIR.
// `polis assets furniture --out DIR`: writes the street furniture models Polis authors (one glTF
// per kind; city/furniture_assets.hpp) into DIR.
// `polis assets icons --out FILE.png`: writes the shop sign icon atlas (city/shop_icon_atlas.hpp).
// `polis assets preview --out FILE.png`: draws every asset of a catalogue in a grid on the CPU,
// to look at them without the engine.
#include <cstdint>
#include <string>

namespace CLI {
class App;
}

namespace polis {

struct AssetsCommand {
  CLI::App* facades = nullptr;
  CLI::App* furniture = nullptr;
  CLI::App* icons = nullptr;
  CLI::App* preview = nullptr;
  std::string facades_out = "assets/facade";
  std::string furniture_out = "assets/furniture";
  std::string icons_out = "out/shop-icons.png";
  uint32_t icon_cell_px = 64;
  std::string preview_catalogue = "assets/facade/catalogue.toml";
  std::string preview_out = "out/facade-assets.png";
  uint32_t preview_tile_px = 360;
  bool parsed() const;
  // Exit code: 0 written, 1 a catalogue warning (preview), 2 nothing could be written.
  int run() const;
};

// Registers `assets` with its subcommands on `app`; `cmd` must outlive parsing.
void addAssetsCommand(CLI::App& app, AssetsCommand& cmd);

}  // namespace polis
