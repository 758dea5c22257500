#include "golden.hpp"

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

namespace polis::test {

namespace fs = std::filesystem;

namespace {

OIIO::ImageBuf toBuffer(const std::vector<uint8_t>& rgba, uint32_t width, uint32_t height) {
  OIIO::ImageSpec spec(static_cast<int>(width), static_cast<int>(height), 4, OIIO::TypeDesc::UINT8);
  OIIO::ImageBuf buf(spec);
  buf.set_pixels(buf.roi(), OIIO::TypeDesc::UINT8, rgba.data());
  return buf;
}

}  // namespace

GoldenResult compareWithGolden(const std::string& name, const std::vector<uint8_t>& rgba,
                               uint32_t width, uint32_t height, double max_bad_fraction,
                               double max_mean_error) {
  const fs::path golden = fs::path(POLIS_GOLDEN_DIR) / (name + ".png");
  const fs::path actual_dir = POLIS_ACTUAL_DIR;
  fs::create_directories(actual_dir);
  OIIO::ImageBuf actual = toBuffer(rgba, width, height);

  if (const char* update = std::getenv("POLIS_UPDATE_GOLDENS"); update && std::string(update) == "1") {
    fs::create_directories(golden.parent_path());
    if (!actual.write(golden.string())) return {false, "cannot write " + golden.string()};
    return {true, "updated " + golden.string()};
  }

  const fs::path actual_file = actual_dir / (name + ".png");
  actual.write(actual_file.string());
  OIIO::ImageBuf expected(golden.string());
  if (!expected.read()) {
    return {false, "golden " + golden.string() + " missing or unreadable (" + expected.geterror() +
                       "); run scripts/update-goldens.sh after checking " + actual_file.string()};
  }
  if (expected.spec().width != static_cast<int>(width) ||
      expected.spec().height != static_cast<int>(height)) {
    return {false, "golden " + golden.string() + " has a different size"};
  }
  auto cmp = OIIO::ImageBufAlgo::compare(actual, expected, 0.1f, 0.02f);
  const double pixels = static_cast<double>(width) * height;
  const double bad_fraction = static_cast<double>(cmp.nfail) / pixels;
  std::ostringstream msg;
  msg << name << ": " << cmp.nfail << " pixels over 10% (" << bad_fraction * 100
      << "%), mean error " << cmp.meanerror << ", max " << cmp.maxerror;
  const bool ok = bad_fraction <= max_bad_fraction && cmp.meanerror <= max_mean_error;
  if (!ok) {
    OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(actual, expected);
    diff = OIIO::ImageBufAlgo::mul(diff, 4.0f);
    const fs::path diff_file = actual_dir / (name + ".diff.png");
    diff.write(diff_file.string());
    msg << "; actual " << actual_file.string() << ", diff " << diff_file.string();
  }
  return {ok, msg.str()};
}

}  // namespace polis::test
