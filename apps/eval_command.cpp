// `polis eval heights`: how well the neighbourhood height estimator predicts heights OSM does
// state, against the per-type default it replaces.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "apps/commands.hpp"
#include "scene/data_paths.hpp"
#include "city/building_spec.hpp"
#include "city/height_estimator.hpp"
#include "importers/osm_import.hpp"

namespace polis {

namespace {

struct ErrorStats {
  double mae = 0;
  double median = 0;
};

ErrorStats errorStats(std::vector<double> abs_errors) {
  ErrorStats s;
  if (abs_errors.empty()) return s;
  for (double e : abs_errors) s.mae += e;
  s.mae /= static_cast<double>(abs_errors.size());
  std::sort(abs_errors.begin(), abs_errors.end());
  s.median = abs_errors[abs_errors.size() / 2];
  return s;
}

}  // namespace

int runEvalHeights(const EvalHeightsArgs& args) {
  if (args.holdout <= 0 || args.holdout >= 1) {
    std::fprintf(stderr, "error: --holdout must be in (0, 1)\n");
    return kExitUnusable;
  }
  DataLookup lookup = findDataFile(args.osm);
  if (!lookup.found) {
    std::fputs(missingDataMessage(args.osm, lookup).c_str(), stderr);
    return kExitUnusable;
  }
  Diagnostics diagnostics;
  OsmImportResult import;
  try {
    import = importOsm(*lookup.found, {}, diagnostics);
  } catch (const OsmImportError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitUnusable;
  }

  std::vector<HeightSample> samples;
  std::vector<double> heights;
  for (const auto& r : import.buildings) {
    if (auto h = taggedTotalHeight(r)) {
      samples.push_back(heightSample(r));
      heights.push_back(*h);
    }
  }
  if (samples.size() < 10) {
    std::fprintf(stderr, "error: %s: only %zu buildings state a height; nothing to evaluate\n",
                 lookup.found->string().c_str(), samples.size());
    return kExitUnusable;
  }

  std::vector<size_t> order(samples.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::mt19937_64 rng(args.seed);
  std::shuffle(order.begin(), order.end(), rng);
  const size_t hidden = std::max<size_t>(1, static_cast<size_t>(args.holdout * order.size()));

  std::vector<HeightSample> train;
  std::vector<double> train_heights;
  for (size_t i = hidden; i < order.size(); ++i) {
    train.push_back(samples[order[i]]);
    train_heights.push_back(heights[order[i]]);
  }
  HeightEstimator estimator(train, train_heights);
  HeightEstimator smooth(std::move(train), std::move(train_heights), {.storey_jitter = false});

  std::vector<double> estimator_errors, smooth_errors, baseline_errors;
  for (size_t i = 0; i < hidden; ++i) {
    const HeightSample& q = samples[order[i]];
    const double truth = heights[order[i]];
    estimator_errors.push_back(std::abs(estimator.estimate(q) - truth));
    smooth_errors.push_back(std::abs(smooth.estimate(q) - truth));
    baseline_errors.push_back(std::abs(defaultHeightForType(q.type) - truth));
  }
  const ErrorStats est = errorStats(estimator_errors);
  const ErrorStats base = errorStats(baseline_errors);
  const ErrorStats flat = errorStats(smooth_errors);
  std::printf("known heights: %zu, held out: %zu (seed %llu)\n", samples.size(), hidden,
              static_cast<unsigned long long>(args.seed));
  // The neighbourhood estimate is what predicts; the storey variation added for rendering is
  // deliberate noise, so it is reported apart.
  std::printf("estimator: MAE %.2f m, median error %.2f m\n", flat.mae, flat.median);
  std::printf("baseline:  MAE %.2f m, median error %.2f m (per-type default)\n", base.mae, base.median);
  std::printf("ratio:     MAE estimator/baseline %.3f (%.0f%% lower)\n", flat.mae / base.mae,
              100.0 * (1.0 - flat.mae / base.mae));
  std::printf("as rendered, with the +-1 storey variation: MAE %.2f m, median error %.2f m, ratio %.3f\n",
              est.mae, est.median, est.mae / base.mae);
  return kExitOk;
}

}  // namespace polis
