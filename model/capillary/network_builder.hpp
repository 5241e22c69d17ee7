#pragma once
// Builds the bridge network over candidate pairs again and again -- every DEM step (capillary_forces.hpp),
// every suction of a fixed skeleton -- with its storage kept between builds: no allocation once sized, the
// fusion incidence rebuilt only when the bridges' particle pairs change. Results are bitwise those of
// build_bridge_forces / build_bridge_network (bridge_network.hpp, which call this) for any thread count:
//   1. per thread, over its contiguous share of the candidates, a block at a time: the queries, then
//      law.evaluate_many() (or evaluate_pairs() with the memos), the block's bridges written in candidate
//      order after the share's earlier ones;
//   2. compaction: each share's bridges moved down after those of the lower shares (none on one thread);
//   3. fusion numbers (fusion.hpp, FusionCounter; a regularised rule: fusion_regularised.hpp) and the fusion
//      rule's forces (its row of fusion_rules()).
#include "capillary/bridge_network.hpp"
#include "dem/cell.hpp"
#include "dem/neighbours.hpp"

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

namespace wetdem::capillary {

// The candidates of one build, read where they are: a CandidatePairs, or the DEM's pair list with the
// particles' positions and the cell, each image pair's branch x_j - x_i computed as the DEM computes it
// (PeriodicCell::branch) when the build reads it, no copy of the list kept.
class CandidateView {
public:
  CandidateView(const CandidatePairs& pairs) : pairs_(&pairs), n_(pairs.size()) {} // NOLINT: implicit
  CandidateView(std::span<const dem::Pair> pairs, const dem::PeriodicCell& cell,
                std::span<const Eigen::Vector3d> position)
      : dem_(pairs), cell_(&cell), position_(position), n_(pairs.size()) {}
  std::size_t size() const { return n_; }
  int i(std::size_t k) const { return pairs_ ? pairs_->i[k] : static_cast<int>(dem_[k].i); }
  int j(std::size_t k) const { return pairs_ ? pairs_->j[k] : static_cast<int>(dem_[k].j); }
  Eigen::Vector3d branch(std::size_t k) const {
    if (pairs_) return pairs_->branch[k];
    const dem::Pair& p = dem_[k];
    return cell_->branch(position_[p.i], position_[p.j], p.shift);
  }

  // f(source) with the source of the candidates (one of the two below, each with i(k), j(k), branch(k) as
  // above): loops over candidates without asking which one at every candidate.
  template <class F> auto visit(F&& f) const {
    if (pairs_) return f(Listed{pairs_});
    return f(FromDem{dem_.data(), cell_, position_.data()});
  }

private:
  struct Listed {
    const CandidatePairs* pairs;
    int i(std::size_t k) const { return pairs->i[k]; }
    int j(std::size_t k) const { return pairs->j[k]; }
    const Eigen::Vector3d& branch(std::size_t k) const { return pairs->branch[k]; }
  };
  struct FromDem {
    const dem::Pair* pairs;
    const dem::PeriodicCell* cell;
    const Eigen::Vector3d* position;
    int i(std::size_t k) const { return static_cast<int>(pairs[k].i); }
    int j(std::size_t k) const { return static_cast<int>(pairs[k].j); }
    Eigen::Vector3d branch(std::size_t k) const {
      return cell->branch(position[pairs[k].i], position[pairs[k].j], pairs[k].shift);
    }
  };
  const CandidatePairs* pairs_ = nullptr;
  std::span<const dem::Pair> dem_;
  const dem::PeriodicCell* cell_ = nullptr;
  std::span<const Eigen::Vector3d> position_;
  std::size_t n_;
};

namespace detail {
// One thread's block of filtered candidates as arrays (vector loops over them: network_builder_kernels.cpp):
// their candidate indices, particles, radii, gaps, branches and unit normals, memos, and the law's answers.
// Blocks instead of arrays over every candidate: a block stays in cache and costs no memory per candidate.
struct QueryBlock {
  static constexpr std::size_t capacity = 128;
  std::size_t n = 0;
  std::size_t candidate[capacity];
  int i[capacity], j[capacity]; // the candidate's particles
  bridge::PairMemo* memo[capacity];
  double r1[capacity], r2[capacity], gap[capacity];
  double branch[3][capacity]; // x_j - x_i, by component
  double normal[3][capacity]; // the branch over its length
  bool exists[capacity];
  double volume[capacity], force[capacity], angle_1[capacity], angle_2[capacity], rupture[capacity];
  bridge::PairAnswers answers() { return {exists, volume, force, angle_1, angle_2, rupture}; }
  // Candidate q: candidate k (particles pi, pj of radii ri, rj), its memo (nullptr: none) and branch.
  void put(std::size_t q, std::size_t k, int pi, int pj, double ri, double rj, bridge::PairMemo* pair_memo,
           const Eigen::Vector3d& l) {
    candidate[q] = k;
    i[q] = pi;
    j[q] = pj;
    r1[q] = ri;
    r2[q] = rj;
    memo[q] = pair_memo;
    branch[0][q] = l.x();
    branch[1][q] = l.y();
    branch[2][q] = l.z();
  }
};
// The length of a branch: Eigen's norm() of it, bit for bit ((x^2 + y^2) + z^2, then the square root).
inline double branch_length(double x, double y, double z) {
  return std::sqrt((x * x + y * y) + z * z);
}
// The block's unit normals (the branch over its length: Eigen's normalized(), bit for bit, without its second
// square root; a zero branch kept) and, with `gaps`, its surface gaps (0 for touching or overlapping spheres,
// within `tolerance` of the smaller radius: a contact). Vector loops (network_builder_kernels.cpp).
void measure_block(QueryBlock& block, bool gaps, double tolerance);
// force[k] = fused_force(f, pendular[k], m[k]) for k < n (fusion.hpp), in vector lanes.
void fused_forces(FusedForce f, std::size_t n, const double* pendular, const int* m, double* force);
// The same in place: force[k] = fused_force(f, force[k], m[k]).
void fuse_forces_in_place(FusedForce f, std::size_t n, const int* m, double* force);
// sum += (-(force[k] n_k)) (x) branch[k] (dem::StressAccumulator::add, the force of i on j) and the sum of
// the forces, over the bridges in order: each element's sum in bridge order, so bitwise the serial loop's.
void add_bridge_stress(std::size_t n, const double* force, const Eigen::Vector3d* normal,
                       const Eigen::Vector3d* branch, Eigen::Matrix3d& sum, double& force_sum);
// Whether the bridges run in increasing i with j >= i (the DEM's sorted pair list): then a particle's bridge
// ends come in bridge order as those on its j side, then the run of bridges on its i side.
bool sorted_by_first_end(const BridgeEnds& ends);
// add_bridge_stress() and the forces on the particles in one pass over bridges sorted by their first end:
// f_i += F n (summed in registers over the run of bridges of particle i), f_j -= F n. Each particle's
// sum in bridge order, so bitwise add_capillary_forces()'s (serial, one thread).
void add_sorted_bridge_forces(const BridgeNetwork& net, Eigen::Vector3d* particle_force, Eigen::Matrix3d& sum,
                              double& force_sum);
// Only the particles' forces of add_sorted_bridge_forces(), the same bits (another thread sums the stress:
// capillary_forces.cpp).
void add_sorted_particle_forces(const BridgeNetwork& net, Eigen::Vector3d* particle_force);
struct FirstFailure; // the failure of the lowest candidate index, over the threads (network_builder.cpp)
} // namespace detail

// What a build keeps of each bridge besides its ends, force and fusion number.
enum class NetworkContent {
  full,   // its pendular volume and force and its branch (build_bridge_network, build_bridge_forces)
  forces, // only what a DEM step reads (the hook, capillary_forces.hpp): no pendular volumes (none asked of
          // the law) and no pendular forces (the force fused in place)
};

class NetworkBuilder {
public:
  // With `rupture_filter`, a candidate farther apart than its rupture gap (the law's rupture_gap of its two
  // radii at this suction, times 1 + 1e-9 against round-off) is not handed to the law: past rupture every law
  // gives exists = false (the BridgeLaw contract of rupture_gap). The rupture gaps are kept per candidate
  // index and reused while its two radii, the law and the suction are unchanged, so the filter pays when the
  // same candidates come again (the DEM's Verlet list between rebuilds), not in a single build.
  // With a law that keeps pair memos (BridgeLaw::pair_memo_values() > 0) each candidate gets a memo instead,
  // which holds its rupture gap (a candidate past it costs the law a comparison), in the builds that need no
  // pendular volumes (the memo path answers none, law.hpp).
  // `content`: what build_forces() keeps (NetworkContent::forces: the DEM hook, 16 B per candidate less and,
  // with memos, no volumes in them); build() keeps everything.
  explicit NetworkBuilder(bool rupture_filter = false, NetworkContent content = NetworkContent::full)
      : rupture_filter_(rupture_filter), content_(content) {}

  // The same network as build_bridge_forces(), into `net` (its storage reused; air and added_volume emptied),
  // with what the constructor's `content` asks for: NetworkContent::forces leaves pendular_volume and
  // pendular_force empty.
  void build_forces(const bridge::BridgeLaw& law, std::span<const double> radius, const CandidateView& pairs,
                    double suction, const CapillarySettings& s, BridgeNetwork& net);
  // The same network as build_bridge_network(), into `net`.
  void build(const bridge::BridgeLaw& law, std::span<const double> radius, const CandidateView& pairs,
             double suction, const CapillarySettings& s, double max_me, double pore_volume,
             BridgeNetwork& net);

  // The bridge ends per particle of the last build's network (for add_capillary_forces).
  const BridgeIncidence& incidence() const { return *incidence_; }
  // The hysteresis rule's state (fused pairs), carried from one build to the next; to hand on to another
  // builder (the relaxed test measures its record with a builder of its own).
  FusionHistory& fusion_history() { return regularised_.history(); }
  // Network rule `contacts`: the pairs (i, j) holding a bridge after the last build, sorted (keys i * 2^32 +
  // j; two periodic images of one pair share a key). A pair apart without contact holds a bridge only if
  // listed. Carried from one build to the next; to hand on to another builder like fusion_history().
  std::vector<std::uint64_t>& held_pairs() { return held_; }

private:
  void build_forces(const bridge::BridgeLaw& law, std::span<const double> radius, const CandidateView& pairs,
                    double suction, const CapillarySettings& s, NetworkContent content, BridgeNetwork& net);
  void update_held_pairs(const BridgeNetwork& net);
  void evaluate_and_compact(const bridge::BridgeLaw& law, std::span<const double> radius,
                            const CandidateView& pairs, double suction, const CapillarySettings& s,
                            NetworkContent content, BridgeNetwork& net);
  // What a thread's share wrote: bridges at its start in `net`, and past its room into its spill.
  struct ShareWrite {
    std::size_t in_place = 0, spilled = 0;
  };
  static constexpr std::size_t no_limit = static_cast<std::size_t>(-1);
  void resize_bridges(BridgeNetwork& net, std::size_t n, NetworkContent content);
  void copy_bridges(const BridgeNetwork& source, std::size_t from, BridgeNetwork& target, std::size_t to,
                    std::size_t count) const;
  void place_spilled(BridgeNetwork& net);
  void prepare_rupture_filter(const bridge::BridgeLaw& law, double suction, const CapillarySettings& s,
                              std::size_t n, bool volumes);
  ShareWrite evaluate_share(const bridge::BridgeLaw& law, std::span<const double> radius,
                            const CandidateView& pairs, double suction, const CapillarySettings& s,
                            std::size_t lo, std::size_t hi, std::size_t start, std::size_t limit,
                            detail::QueryBlock& block, detail::FirstFailure& failure, BridgeNetwork& net,
                            BridgeNetwork& spill);
  std::size_t fill_block(const bridge::BridgeLaw& law, std::span<const double> radius,
                         const CandidateView& pairs, double suction, const CapillarySettings& s,
                         std::size_t k, std::size_t hi, detail::QueryBlock& block);
  double rupture_gap(const bridge::BridgeLaw& law, std::size_t k, double ri, double rj, double suction,
                     const CapillarySettings& s);

  bool rupture_filter_;
  NetworkContent content_;
  NetworkContent building_ = NetworkContent::full; // what the build under way keeps
  bool filter_gaps_ = false; // this build filters by the kept rupture gaps (the filter, a law without memos)
  std::vector<detail::QueryBlock> blocks_; // per thread
  std::vector<bridge::PairMemo> memo_;     // rupture filter, a law keeping pair memos: per candidate
  // Per thread: where its share writes (and, last, the room's end), what it wrote, its spilled bridges; the
  // bridges of each share in the last build, and its candidate count (the next build's starts).
  std::vector<std::size_t> start_;
  std::vector<ShareWrite> share_write_;
  std::vector<BridgeNetwork> spills_;
  std::vector<std::size_t> share_count_;
  std::size_t last_candidates_ = 0;
  // Rupture filter: per candidate, the radii its rupture gap was computed for, and the gap.
  std::vector<double> rupture_ri_, rupture_rj_, rupture_;
  const bridge::BridgeLaw* rupture_law_ = nullptr;
  double rupture_suction_ = 0, rupture_angle_ = 0, rupture_gamma_ = 0;
  std::vector<std::uint64_t> held_; // network rule contacts: the pairs holding a bridge, sorted
  FusionCounter fusion_;
  RegularisedFusion regularised_;
  const BridgeIncidence* incidence_ = &fusion_.incidence(); // of the last build
};

} // namespace wetdem::capillary
