#pragma once
// A PNG plot of frame time along a benchmark flight: per-pass GPU times stacked per frame, and
// reference lines (other modes of the same run) over them.
#include <filesystem>
#include <string>
#include <vector>

namespace polis {

struct PlotSeries {
  std::string name;
  std::vector<double> values;  // one per frame, milliseconds
};

struct FramePlot {
  std::string title;
  std::vector<PlotSeries> stacked;  // drawn bottom up, filled
  std::vector<PlotSeries> lines;    // drawn over the stack
};

// Writes a width x height RGBA PNG; false with `error` when the file cannot be written.
bool writeFramePlot(const std::filesystem::path& file, const FramePlot& plot, uint32_t width,
                    uint32_t height, std::string& error);

}  // namespace polis
