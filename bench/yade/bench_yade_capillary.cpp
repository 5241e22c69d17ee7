// wetdem side of the wetdem/Yade capillary benchmark (bench/yade/run.sh): on the packing Yade gets, time one
// capillary update at each suction -- bridges from the law at every candidate pair, fusion numbers, the
// fusion variant's forces, the forces summed on the particles (after resetting them, as Yade's ForceResetter)
// -- and write the CSV the comparison reads (same columns as yade_capillary.py). The candidate pairs are
// searched once, like Yade's collider on a fixed skeleton (not timed on either side); the updates reuse one
// capillary::NetworkBuilder (storage kept from step to step, as Yade keeps its interactions).
//
//   bench_yade_capillary --packing P.txt --suctions 100,1000 --out wetdem.csv [--law toroidal] [--variant
//   reduce]
//                        [--path drying] [--surface-tension 0.0728] [--benchmark_min_time=0.5]
// Threads: OMP_NUM_THREADS.
#include "bridge/law.hpp"
#include "capillary/bridge_network.hpp"
#include "capillary/network_builder.hpp"
#include "capillary/suction_test.hpp"
#include "core/errors.hpp"
#include "detection_range.hpp"
#include "io/atomic_file.hpp"
#include "packing_text.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <benchmark/benchmark.h>
#include <cstdio>
#include <map>
#include <numeric>
#include <omp.h>
#include <sstream>

namespace {
using namespace wetdem;

// Keeps each benchmark's wall time and main-thread CPU time per iteration (s), printing the usual console
// table.
class CaptureReporter : public benchmark::ConsoleReporter {
public:
  std::map<std::string, double> seconds, cpu_seconds;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Iteration && r.iterations > 0) {
        const double unit = benchmark::GetTimeUnitMultiplier(r.time_unit);
        seconds[r.run_name.function_name] = r.GetAdjustedRealTime() / unit;
        cpu_seconds[r.run_name.function_name] = r.GetAdjustedCPUTime() / unit;
      }
    ConsoleReporter::ReportRuns(runs);
  }
};

struct Summary {
  std::size_t bridges = 0;
  double volume = 0, mean_force = 0, mean_fusion = 0;
  double bridge_gap_ratio = 0, rupture_gap_ratio = 0; // Yade's detection range (detection_range.hpp)
};

Summary summarise(const capillary::BridgeNetwork& net) {
  Summary s;
  s.bridges = net.size();
  s.volume = std::accumulate(net.pendular_volume.begin(), net.pendular_volume.end(), 0.0);
  if (s.bridges == 0) return s;
  s.mean_force = std::accumulate(net.force.begin(), net.force.end(), 0.0) / static_cast<double>(s.bridges);
  s.mean_fusion = capillary::mean_fusion_number(net.fusion);
  return s;
}

// Registers a wall-time benchmark "<what>/Su=<su>" in ms; returns its name.
template <class F> std::string register_ms(const char* what, double su, F&& body) {
  char name[80];
  std::snprintf(name, sizeof name, "%s/Su=%.6g", what, su);
  benchmark::RegisterBenchmark(name, std::forward<F>(body))->Unit(benchmark::kMillisecond)->UseRealTime();
  return name;
}

std::vector<double> parse_list(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) v.push_back(std::stod(item));
  return v;
}
} // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv); // removes the --benchmark_* flags
  CLI::App app{"wetdem side of the wetdem/Yade capillary benchmark"};
  std::string packing_file, suction_text, out, law_name = "toroidal", table_file, variant = "reduce",
                                               path = "drying";
  double gamma = 0.0728;
  app.add_option("--packing", packing_file, "packing text file (bench/yade/packing_text.hpp)")->required();
  app.add_option("--suctions", suction_text, "comma-separated suctions (Pa), increasing")->required();
  app.add_option("--out", out, "CSV written here")->required();
  app.add_option("--law", law_name, "bridge law")->capture_default_str();
  app.add_option("--table-file", table_file, "table law's HDF5 file (law = table)");
  app.add_option("--variant", variant, "fusion variant: none, binary, reduce, paper")->capture_default_str();
  app.add_option("--path", path, "drying (bridges up to rupture) or wetting (contacts only)")
      ->capture_default_str();
  app.add_option("--surface-tension", gamma, "N/m")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  try {
    const dem::Packing packing = bench::read_packing_text(packing_file);
    const auto law = bridge::make_bridge_law(law_name, {table_file});
    capillary::CapillarySettings s;
    s.variant = capillary::parse_fusion_variant(variant);
    s.path = capillary::parse_wetting_path(path);
    s.surface_tension = gamma;
    const std::vector<double> suctions = parse_list(suction_text);
    capillary::SuctionTestSettings program;
    program.capillary = s;
    program.suctions = suctions;
    capillary::validate_suction_program(program);

    double range = 0.0;
    for (double su : suctions)
      range = std::max(range, capillary::bridge_search_range(*law, packing.particles.max_radius(), su, s));
    const capillary::CandidatePairs pairs = capillary::candidate_pairs(packing, range, s.contact_tolerance);
    const double pore_volume = packing.cell.volume() - packing.particles.solid_volume();
    const double max_me = capillary::resolve_max_me(packing, program);
    const std::span<const double> radius(packing.particles.radius);

    // Per suction: the capillary update, and the fusion numbers alone on its bridges (where the time goes).
    std::vector<Summary> summaries;
    std::vector<capillary::BridgeEnds> ends;
    for (double su : suctions) {
      const capillary::BridgeNetwork net =
          capillary::build_bridge_network(*law, radius, pairs, su, s, max_me, pore_volume);
      Summary sum = summarise(net);
      sum.bridge_gap_ratio = bench::bridge_gap_ratio(radius, net);
      const auto [r_lo, r_hi] = std::minmax_element(radius.begin(), radius.end());
      sum.rupture_gap_ratio = bench::rupture_gap_ratio(*law, *r_lo, *r_hi, su, s);
      summaries.push_back(sum);
      ends.push_back(net.ends);
    }
    std::vector<std::string> update_names, fusion_names;
    for (std::size_t k = 0; k < suctions.size(); ++k) {
      const double su = suctions[k];
      update_names.push_back(register_ms("capillary_update", su, [&, su](benchmark::State& st) {
        std::vector<Eigen::Vector3d> force(packing.particles.size());
        capillary::NetworkBuilder builder; // storage kept between steps, like Yade's interactions
        capillary::BridgeNetwork net;
        for (auto _ : st) {
          std::fill(force.begin(), force.end(), Eigen::Vector3d::Zero());
          builder.build(*law, radius, pairs, su, s, max_me, pore_volume, net);
          capillary::add_capillary_forces(net, builder.incidence(), force);
          benchmark::DoNotOptimize(force.data());
        }
      }));
      fusion_names.push_back(register_ms("fusion_numbers", su, [&, k](benchmark::State& st) {
        capillary::FusionCounter counter;
        std::vector<int> m;
        for (auto _ : st) {
          counter.count(packing.particles.size(), ends[k], m);
          benchmark::DoNotOptimize(m.data());
        }
      }));
    }
    CaptureReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);

    std::string csv = "suction_Pa,particles,threads,bridges,total_volume_m3,mean_force_N,mean_fusion_number,"
                      "capillary_s_per_step,candidate_pairs,fusion_s_per_step,capillary_cpu_s_per_step,"
                      "bridge_gap_ratio,rupture_gap_ratio\n";
    for (std::size_t k = 0; k < suctions.size(); ++k) {
      const Summary& m = summaries[k];
      char row[512];
      std::snprintf(row, sizeof row, "%.17g,%zu,%d,%zu,%.17g,%.17g,%.17g,%.17g,%zu,%.17g,%.17g,%.17g,%.17g\n",
                    suctions[k], packing.particles.size(), omp_get_max_threads(), m.bridges, m.volume,
                    m.mean_force, m.mean_fusion, reporter.seconds[update_names[k]], pairs.size(),
                    reporter.seconds[fusion_names[k]], reporter.cpu_seconds[update_names[k]], m.bridge_gap_ratio,
                    m.rupture_gap_ratio);
      csv += row;
    }
    io::write_text_atomically(out, csv);
  } catch (const InputError& e) {
    std::fprintf(stderr, "bench_yade_capillary: %s\n", e.what());
    return 2;
  }
  return 0;
}
