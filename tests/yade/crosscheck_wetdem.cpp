// wetdem side of the ctest "yade: contacts-only menisci and fusion numbers per bridge" (crosscheck.sh).
//
//   crosscheck_wetdem packing --out P.txt [--n 2400] [--seed 1] [--r0 5e-5] [--squeeze 0.85]
//   crosscheck_wetdem bridges --packing P.txt --suctions-Pa a,b,... --out W.csv [--law young-laplace]
//                             [--network contacts] [--angle-rule yade-id-order]
//
// packing: a ternary packing, radii r0, 2 r0, 4 r0 (PSD span 4; number fractions 0.70, 0.25, 0.05) so that
// every pair's radius ratio (1, 2, 4) is one of Yade's table files: random sequential addition (largest
// first) in a periodic cube at solid fraction 0.30, then positions and cell scaled by `squeeze`, so that
// neighbours overlap (fixed spheres: no mechanics; both codes take an overlap as gap 0).
// bridges: per suction, in the order given (drying), every bridge of capillary::NetworkBuilder with fusion
// variant `reduce` (F / (1 + m), Yade's binaryFusion = False), one CSV row per bridge: suction_Pa, i, j (the
// packing file's order = Yade's body ids), volume_m3, fusion, force_N, angle_i, angle_j (rad).
#include "bridge/law.hpp"
#include "capillary/network_builder.hpp"
#include "capillary/suction_test.hpp"
#include "core/errors.hpp"
#include "packing_text.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <random>
#include <sstream>

using namespace wetdem;

namespace {
double uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

dem::Packing ternary_packing(std::size_t n, std::uint64_t seed, double r0, double squeeze) {
  std::vector<double> radii;
  const std::size_t n4 = n / 20, n2 = n / 4;
  for (std::size_t k = 0; k < n; ++k)
    radii.push_back(k < n4 ? 4 * r0 : k < n4 + n2 ? 2 * r0 : r0); // largest first
  double solid = 0;
  for (double r : radii)
    solid += dem::sphere_volume(r);
  const double edge = std::cbrt(solid / 0.30);
  std::mt19937_64 rng(seed);
  std::vector<dem::Vec3> x;
  const auto min_image = [&](double d) { return d - edge * std::round(d / edge); };
  for (double r : radii) {
    for (int attempt = 0;; ++attempt) {
      require_input(attempt < 100000, "ternary packing", static_cast<double>(x.size()),
                    "spheres placed before random sequential addition got stuck");
      const dem::Vec3 c{uniform(rng) * edge, uniform(rng) * edge, uniform(rng) * edge};
      bool free = true;
      for (std::size_t k = 0; k < x.size() && free; ++k) {
        const dem::Vec3 d{min_image(c.x() - x[k].x()), min_image(c.y() - x[k].y()),
                          min_image(c.z() - x[k].z())};
        const double s = r + radii[k];
        free = d.squaredNorm() >= s * s;
      }
      if (free) {
        x.push_back(c);
        break;
      }
    }
  }
  dem::Packing p;
  p.cell = dem::PeriodicCell(dem::Vec3::Constant(edge * squeeze));
  for (std::size_t k = 0; k < x.size(); ++k)
    p.particles.add(squeeze * x[k], radii[k]);
  p.particles.freeze_all();
  return p;
}

std::vector<double> parse_list(const std::string& s) {
  std::vector<double> v;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    v.push_back(std::stod(item));
  return v;
}

void write_bridges(const std::string& packing_file, const std::string& suctions, const std::string& law_name,
                   const std::string& network, const std::string& angle_rule, const std::string& out) {
  const dem::Packing p = bench::read_packing_text(packing_file);
  const auto law = bridge::make_bridge_law(law_name, {});
  capillary::CapillarySettings s;
  s.variant = capillary::FusionVariant::reduce;
  s.network = capillary::parse_bridge_network_rule(network);
  s.angle_rule = capillary::parse_fusion_angle_rule(angle_rule);
  const std::vector<double> su = parse_list(suctions);
  double range = 0.0;
  for (double x : su)
    range = std::max(range, capillary::bridge_search_range(*law, p.particles.max_radius(), x, s));
  const capillary::CandidatePairs pairs = capillary::candidate_pairs(p, range, s.contact_tolerance);
  capillary::NetworkBuilder builder;
  capillary::BridgeNetwork net;
  std::FILE* f = std::fopen(out.c_str(), "w");
  require_input(f != nullptr, "--out", 0.0, "a writable file");
  std::fprintf(f, "suction_Pa,i,j,volume_m3,fusion,force_N,angle_i,angle_j\n");
  for (double x : su) {
    builder.build_forces(*law, p.particles.radius, pairs, x, s, net);
    for (std::size_t k = 0; k < net.size(); ++k)
      std::fprintf(f, "%.17g,%d,%d,%.17g,%d,%.17g,%.17g,%.17g\n", x, net.ends.i[k], net.ends.j[k],
                   net.pendular_volume[k], net.fusion[k], net.force[k], net.ends.angle_i[k],
                   net.ends.angle_j[k]);
    std::printf("wetdem: Su = %g Pa: %zu bridges over %zu candidate pairs\n", x, net.size(), pairs.size());
  }
  std::fclose(f);
}
} // namespace

int main(int argc, char** argv) {
  CLI::App app{"wetdem side of the Yade per-bridge cross-check"};
  app.require_subcommand(1);
  std::string out, packing, suctions, law = "young-laplace", network = "contacts",
                                      angle_rule = "yade-id-order";
  std::size_t n = 2400;
  std::uint64_t seed = 1;
  double r0 = 5e-5, squeeze = 0.85;
  auto* pk = app.add_subcommand("packing", "ternary packing r0, 2 r0, 4 r0 with overlapping neighbours");
  pk->add_option("--out", out)->required();
  pk->add_option("--n", n)->capture_default_str();
  pk->add_option("--seed", seed)->capture_default_str();
  pk->add_option("--r0", r0)->capture_default_str();
  pk->add_option("--squeeze", squeeze)->capture_default_str();
  auto* br = app.add_subcommand("bridges", "per-bridge CSV at each suction");
  br->add_option("--packing", packing)->required();
  br->add_option("--suctions-Pa", suctions)->required();
  br->add_option("--out", out)->required();
  br->add_option("--law", law)->capture_default_str();
  br->add_option("--network", network)->capture_default_str();
  br->add_option("--angle-rule", angle_rule)->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    if (pk->parsed())
      bench::write_packing_text(out, ternary_packing(n, seed, r0, squeeze));
    else
      write_bridges(packing, suctions, law, network, angle_rule, out);
  } catch (const std::exception& e) {
    std::cerr << "crosscheck_wetdem: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
