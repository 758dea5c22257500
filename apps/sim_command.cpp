#include "apps/sim_command.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "apps/commands.hpp"
#include "scene/lane_fit.hpp"
#include "scene/session.hpp"
#include "scene/traffic_view.hpp"
#include "support/atomic_file.hpp"
#include "traffic/calibration.hpp"
#include "traffic/sumo_network.hpp"
#include "traffic/way_counts.hpp"

namespace polis {
namespace fs = std::filesystem;
namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string clock(double s) {
  char text[16];
  const int minutes = int(std::lround(s / 60.0));
  std::snprintf(text, sizeof text, "%02d:%02d", (minutes / 60) % 24, minutes % 60);
  return text;
}

TrafficOptions trafficOptions(const SimCommand& cmd, const Session& session) {
  TrafficOptions options = trafficOptionsOf(session);
  if (cmd.seed) options.seed = *cmd.seed;
  if (cmd.density) options.insertion_density = *cmd.density;
  return options;
}

// The counts to calibrate to: an edgedata file as they are, or counts by OSM way (CSV) placed
// on the edges of the scene's network for one hour.
std::optional<EdgeCounts> countsFor(const SimCommand& cmd, const NetEdges* net, Diagnostics& diagnostics) {
  if (fs::path(cmd.counts).extension() != ".csv") return readEdgeCounts(cmd.counts, diagnostics);
  if (!net) {
    diagnostics.warn("traffic-counts", cmd.counts, "counts by OSM way need the scene's network (--scene or --osm)");
    return std::nullopt;
  }
  const auto by_way = readWayCountsCsv(cmd.counts, diagnostics);
  if (!by_way) return std::nullopt;
  const int hour = cmd.count_hour.value_or(by_way->front().hour);
  return edgeCountsForHour(*by_way, hour, *net, diagnostics);
}

int runCalibrate(const SimCommand& cmd) {
  Diagnostics diagnostics;
  auto report = [&] {
    if (diagnostics.count()) diagnostics.print(stderr);
  };
  std::string net_file = cmd.net;
  std::optional<NetEdges> net;
  if (net_file.empty()) {
    // The scene's own network, laid out as its streets.
    int exit_code = kExitOk;
    auto session = openSession(cmd.source, exit_code);
    if (!session) return exit_code;
    const auto network =
        buildSumoNetwork(session->osm_file, defaultSumoCacheDir(), diagnostics, &session->city.import.streets);
    if (!network) {
      report();
      return kExitUnusable;
    }
    net_file = network->net_file.string();
    std::string error;
    net = readNetEdges(network->net_file, error);
    if (!net) {
      diagnostics.warn("traffic-network", net_file, error);
      report();
      return kExitUnusable;
    }
  }
  const auto counts = countsFor(cmd, net ? &*net : nullptr, diagnostics);
  if (!counts) {
    report();
    return kExitUnusable;
  }
  CalibrationOptions options;
  options.seed = cmd.seed.value_or(42);
  options.hold_out_every = cmd.hold_out_every;
  options.begin_s = cmd.begin_s;
  options.end_s = cmd.end_s;
  if (net) options.candidate_period_s = kCityCandidatePeriodS;
  const auto result = calibrateToCounts(net_file, *counts, options, cmd.work_dir, diagnostics);
  report();
  if (!result) return kExitUnusable;
  std::printf("%zu routes sampled; GEH on hourly flows:\n", result->vehicles);
  std::printf("%-24s %8s %9s %6s\n", "edge", "counted", "simulated", "GEH");
  for (const EdgeComparison& e : result->edges)
    std::printf("%-24s %8.0f %9.0f %6.2f%s\n", e.edge.c_str(), e.counted, e.simulated, e.geh,
                e.calibrated ? "" : "  (held out)");
  std::printf("GEH < 5 on %.0f%% of the calibrated edges", 100 * result->calibrated_share);
  if (cmd.hold_out_every) std::printf(", %.0f%% of the held-out ones", 100 * result->held_out_share);
  std::printf("\n");
  return result->calibrated_share == 1.0 ? kExitOk : kExitWarnings;
}

// Network and demand from the warm-up start to the stretch's end, with what each took.
std::optional<PreparedTraffic> prepareFor(const SimCommand& cmd, const Session& session, Diagnostics& diagnostics) {
  const double begin = cmd.hour * 3600.0;
  const auto started = std::chrono::steady_clock::now();
  std::fprintf(stderr, "traffic: network and demand %s-%s (warm-up from %s) ...\n", clock(begin).c_str(),
               clock(begin + cmd.duration_s).c_str(), clock(begin - kTrafficWarmUpS).c_str());
  auto traffic = prepareTraffic(session, std::max(0.0, begin - kTrafficWarmUpS), begin + cmd.duration_s,
                                trafficOptions(cmd, session), diagnostics);
  if (!traffic) return std::nullopt;
  std::fprintf(stderr, "traffic: network %s (%s), %zu route files, %.1f s\n",
               traffic->network.net_file.string().c_str(), traffic->network.from_cache ? "cached" : "built",
               traffic->routes.size(), secondsSince(started));
  return traffic;
}

int runPrepare(const SimCommand& cmd) {
  int exit_code = kExitOk;
  auto session = openSession(cmd.source, exit_code);
  if (!session) return exit_code;
  Diagnostics diagnostics;
  const auto traffic = prepareFor(cmd, *session, diagnostics);
  if (diagnostics.count()) diagnostics.print(stderr);
  if (!traffic) return kExitUnusable;
  for (const auto& file : traffic->routes) std::printf("%s\n", file.string().c_str());
  return kExitOk;
}

int runStats(const SimCommand& cmd) {
  int exit_code = kExitOk;
  auto session = openSession(cmd.source, exit_code);
  if (!session) return exit_code;
  Diagnostics diagnostics;
  auto fail = [&] {
    diagnostics.print(stderr);
    return kExitUnusable;
  };
  const auto traffic = prepareFor(cmd, *session, diagnostics);
  if (!traffic) return fail();
  std::string error;
  const auto net = readNetEdges(traffic->network.net_file, error);
  if (!net) {
    diagnostics.warn("traffic-network", traffic->network.net_file.string(), error);
    return fail();
  }
  auto sim = startTraffic(*session, *traffic, 1.0, trafficOptions(cmd, *session).seed, diagnostics);
  if (!sim) return fail();
  const double begin = cmd.hour * 3600.0;
  const auto started = std::chrono::steady_clock::now();
  sim->advanceTo(begin);
  if (traffic->calibration && !traffic->calibration->edges.empty()) {
    std::printf("cars calibrated to the counts of %s:00: GEH < 5 on %.0f%% of %zu counted edges\n",
                clock(traffic->begin_s).substr(0, 2).c_str(), 100 * traffic->calibration->calibrated_share,
                traffic->calibration->edges.size());
    for (const EdgeComparison& e : traffic->calibration->edges)
      std::printf("  %-22s counted %6.0f simulated %6.0f GEH %5.2f\n", e.edge.c_str(), e.counted, e.simulated, e.geh);
  }
  LaneFit fit(session->city.import, *net);
  std::size_t samples = 0, vehicle_samples = 0, max_vehicles = 0;
  double speed_sum = 0;
  for (double t = begin; t <= begin + cmd.duration_s + 1e-6; t += cmd.sample_s) {
    sim->advanceTo(t);
    const std::vector<VehicleState> vehicles = sim->vehicles();
    ++samples;
    vehicle_samples += vehicles.size();
    max_vehicles = std::max(max_vehicles, vehicles.size());
    for (const VehicleState& v : vehicles) {
      speed_sum += v.speed_mps;
      fit.add(v);
    }
  }
  const double simulated_in = secondsSince(started);
  const LaneFitReport r = fit.report();
  const NetworkAgreement a = fit.agreement();
  const double mean_vehicles = samples ? double(vehicle_samples) / double(samples) : 0.0;
  const double mean_speed = vehicle_samples ? speed_sum / double(vehicle_samples) : 0.0;
  std::printf("%s-%s, %zu samples every %.0f s (simulated in %.1f s)\n", clock(begin).c_str(),
              clock(begin + cmd.duration_s).c_str(), samples, cmd.sample_s, simulated_in);
  std::printf("vehicles: %.0f on average, %zu at most; mean speed %.1f km/h\n", mean_vehicles, max_vehicles,
              mean_speed * 3.6);
  std::printf("on the rendered lanes: median %.2f m, 99th percentile %.2f m, max %.2f m over %zu positions\n",
              r.median_m, r.p99_m, r.max_m, r.measured);
  std::printf("  not measured: %zu in junctions, %zu on ways the city lacks, %zu on lanes our street lacks\n",
              r.in_junction, r.unknown_way, r.extra_lane);
  for (const OffLaneEdge& e : r.worst)
    std::printf("  off the lane on %s: %zu positions, %.2f m on average (%s)\n", e.edge.c_str(), e.positions,
                e.mean_m, e.why.c_str());
  std::printf("network vs streets: %zu of %zu edges with another number of road lanes; %zu joined junctions\n",
              a.lane_count_differs, a.edges, a.joined_junctions);
  if (!cmd.json.empty()) {
    char text[1024];
    std::snprintf(text, sizeof text,
                  "{\n  \"begin_s\": %.0f,\n  \"duration_s\": %.0f,\n  \"samples\": %zu,\n"
                  "  \"mean_vehicles\": %.1f,\n  \"max_vehicles\": %zu,\n  \"mean_speed_kmh\": %.2f,\n"
                  "  \"lane_fit\": {\"measured\": %zu, \"median_m\": %.3f, \"p99_m\": %.3f, \"max_m\": %.3f,"
                  " \"in_junction\": %zu, \"unknown_way\": %zu, \"extra_lane\": %zu},\n"
                  "  \"network\": {\"edges\": %zu, \"lane_count_differs\": %zu, \"joined_junctions\": %zu}\n}\n",
                  begin, cmd.duration_s, samples, mean_vehicles, max_vehicles, mean_speed * 3.6, r.measured,
                  r.median_m, r.p99_m, r.max_m, r.in_junction, r.unknown_way, r.extra_lane, a.edges,
                  a.lane_count_differs, a.joined_junctions);
    if (std::string error = writeFileAtomically(cmd.json, text); !error.empty()) {
      std::fprintf(stderr, "error: %s\n", error.c_str());
      return kExitUnusable;
    }
  }
  if (diagnostics.count()) diagnostics.print(stderr);
  return kExitOk;
}

}  // namespace

bool SimCommand::parsed() const {
  return (calibrate && calibrate->parsed()) || (prepare && prepare->parsed()) || (stats && stats->parsed());
}

void addSimCommand(CLI::App& app, SimCommand& cmd, void (*add_source)(CLI::App&, SourceArgs&)) {
  auto* sim = app.add_subcommand("sim", "Traffic simulation tools (SUMO)");
  sim->require_subcommand(1);
  cmd.calibrate = sim->add_subcommand(
      "calibrate", "Calibrate random demand to traffic counts (routeSampler) and report GEH per counted edge");
  add_source(*cmd.calibrate, cmd.source);
  cmd.calibrate->add_option("--net", cmd.net, "SUMO network (.net.xml or .net.xml.gz); default: the scene's");
  cmd.calibrate->add_option("--counts", cmd.counts,
                            "Counts: SUMO edgedata XML (attribute entered), or CSV by OSM way "
                            "(way,direction,hour,count) for the scene's network")
      ->required();
  cmd.calibrate->add_option("--count-hour", cmd.count_hour, "With CSV counts: the hour to calibrate (default: the first row's)")
      ->check(CLI::Range(0, 23));
  cmd.calibrate->add_option("--work-dir", cmd.work_dir, "Where the routes and outputs go")->capture_default_str();
  cmd.calibrate->add_option("--seed", cmd.seed, "Seed of the candidate routes and the sampling (default 42)");
  cmd.calibrate->add_option("--hold-out", cmd.hold_out_every,
                            "Leave every N-th counted edge out of the calibration, only compare it (0: none)")
      ->capture_default_str();
  cmd.calibrate->add_option("--begin", cmd.begin_s, "Interval start (s) instead of the counts file's");
  cmd.calibrate->add_option("--end", cmd.end_s, "Interval end (s) instead of the counts file's");

  cmd.prepare = sim->add_subcommand("prepare", "Build and cache the scene's SUMO network and demand");
  cmd.stats = sim->add_subcommand(
      "stats", "Simulate a stretch of the scene's day: vehicles, mean speed, fit to the rendered lanes");
  for (CLI::App* sub : {cmd.prepare, cmd.stats}) {
    add_source(*sub, cmd.source);
    sub->add_option("--hour", cmd.hour, "Local time the stretch starts at (hours, 8.25 = 08:15)")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 24.0));
    sub->add_option("--duration", cmd.duration_s, "Length of the stretch (s)")
        ->capture_default_str()
        ->check(CLI::Range(1.0, 86400.0));
    sub->add_option("--density", cmd.density,
                    "Cars departing per hour per km of lane, the day's mean (default: the scene's, else 10)")
        ->check(CLI::Range(0.01, 100000.0));
    sub->add_option("--seed", cmd.seed, "Seed of the demand and the simulation (default: the scene's, else 42)");
  }
  cmd.stats->add_option("--sample", cmd.sample_s, "Read the vehicles every this many seconds")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 3600.0));
  cmd.stats->add_option("--json", cmd.json, "Also write the figures as JSON here");
}

int SimCommand::run() const {
  if (calibrate && calibrate->parsed()) return runCalibrate(*this);
  if (prepare && prepare->parsed()) return runPrepare(*this);
  return runStats(*this);
}

}  // namespace polis
