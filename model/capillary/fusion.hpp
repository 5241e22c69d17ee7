#pragma once
// Fusion of liquid bridges (Wang & Li 2015, section 2.3): two bridges on the same particle overlap when their
// wetted caps on that particle intersect or touch, i.e. the angle between their branch vectors seen from that
// particle is at most the sum of their filling angles ON THAT PARTICLE. With unequal radii the two ends of a
// bridge have different filling angles; each end's own angle is used (Yade picks the angle by interaction id
// order, which is wrong for unequal radii). The test is the exact acos(u_a . u_c) <= da + dc (Yade
// approximates acos), decided by its cosine form away from the boundary (fusion.cpp, caps_meet);
// tests/capillary/test_fusion.cpp checks the two against each other.
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace wetdem::capillary {

// The geometry the fusion test needs, one entry per bridge (structure of arrays).
struct BridgeEnds {
  std::vector<int> i, j;                // particle indices (i == j: a sphere and its own periodic image)
  std::vector<Eigen::Vector3d> normal;  // unit branch vector from i towards j (periodic minimum image)
  std::vector<double> angle_i, angle_j; // filling angles on particle i and on particle j, rad
  std::size_t size() const { return i.size(); }
  void clear();
  void resize(std::size_t n);
  void push_back(int pi, int pj, const Eigen::Vector3d& n, double delta_i, double delta_j);
};

// The bridge ends on each particle (compressed rows): the ends on particle p are end[offset[p] ..
// offset[p+1]), each encoded as 2 * bridge + (0 for the i end, 1 for the j end), in increasing bridge order.
// A particle's sums over its bridges taken in this order are those of a serial loop over the bridges
// (deterministic).
class BridgeIncidence {
public:
  std::vector<std::uint32_t> offset, end;
  std::vector<std::uint32_t> slot;       // slot[e]: the position of end e in `end` (empty unless asked for)
  std::vector<std::uint32_t> self_image; // the particles with a bridge to their own image, increasing
  // Builds the rows for these bridges (and `slot` if `with_slots`); kept as they are when the bridges join
  // the same particle pairs, in the same order, as at the last update (a DEM step between pair-list
  // rebuilds), which costs a comparison. Throws InputError if an end is not an existing particle. Returns
  // whether the rows were rebuilt.
  bool update(std::size_t particle_count, const BridgeEnds& bridges, bool with_slots = true);

private:
  std::size_t particles_ = 0;
  std::vector<int> i_, j_; // the particle pairs the rows were built for
};

// Which filling angle the fusion test takes at each end of a bridge (scene key [fusion] angle_rule).
enum class FusionAngleRule {
  own, // each end its own filling angle (angle_i on particle i, angle_j on particle j): the geometry
  // Emulates Yade 2023.02a (Law2_ScGeom_CapillaryPhys_Capillarity): the law stores the larger of the two
  // filling angles, capped at 90 deg, as the interaction's Delta1 and the smaller as Delta2, and checkFusion
  // takes Delta1 at the body that is the interaction's id1 (the lower id) and Delta2 at the other, whichever
  // sphere is the smaller. Here: max(angle_i, angle_j), at most pi / 2, at the end on the lower particle
  // index, min(angle_i, angle_j) at the other. Equal spheres: the same as `own`. (Behaviour described from
  // Yade's source, none of it copied; shared/paper/NOTES.md.)
  yade_id_order,
};
FusionAngleRule parse_fusion_angle_rule(const std::string& name); // InputError naming the allowed values
std::string to_string(FusionAngleRule r);
// The angle the fusion test uses at one end of bridge k (j_end: the end on particle j) under `rule`.
double fusion_test_angle(const BridgeEnds& b, std::size_t k, bool j_end, FusionAngleRule rule);

// Fusion numbers: m[b] = number of other bridges whose caps overlap bridge b's cap on particle i[b], plus the
// number overlapping it on particle j[b] (the paper's m_i, counted on both particles).
// Deterministic and race-free with OpenMP: each bridge end is only written while its particle is processed.
// `rule`: which filling angle each end takes (FusionAngleRule; own = the ends' own angles).
std::vector<int> fusion_numbers(std::size_t particle_count, const BridgeEnds& bridges,
                                FusionAngleRule rule = FusionAngleRule::own);

// The same with storage kept between calls (the per-bridge arrays not reallocated once sized, only a small
// per-thread scratch of one lane group's ends per call; the incidence and its lane groups are rebuilt only
// when the bridges' particle pairs change): for the DEM, which asks every step.
class FusionCounter {
public:
  // m is resized to bridges.size(); the same numbers as fusion_numbers().
  void count(std::size_t particle_count, const BridgeEnds& bridges, std::vector<int>& m,
             FusionAngleRule rule = FusionAngleRule::own);
  // The incidence of the last count() (its rows order the per-particle force sums).
  const BridgeIncidence& incidence() const { return incidence_; }

  // The particles in lane groups (fusion.cpp, count_group): 16 particles of similar end counts side by side,
  // one lane each, their ends slot by slot; rebuilt with the incidence.
  struct LaneGroups {
    bool built = false;
    std::vector<std::uint32_t> begin; // group g's positions [begin[g], begin[g + 1]): 16 a slot
    std::vector<std::uint32_t> end;   // per position: the end code in that slot and lane (a pad: fusion.cpp)
    std::vector<std::uint16_t> pads;  // per slot: its lanes that are pads
    std::vector<std::uint32_t> particle; // 16 per group: each lane's particle, or none
    std::vector<std::uint16_t> exact;    // per group: the lanes whose particle has a bridge to its own image
    std::vector<std::uint32_t> alone;    // particles with too many ends for a group, counted one by one
  };

private:
  BridgeIncidence incidence_;
  LaneGroups groups_;
  // Per bridge end (code 2 k + 0 / 1): the number of other ends overlapping it on its particle. The ends'
  // geometry is gathered per group, into per-thread scratch.
  std::vector<int> end_overlaps_;
};

// Mean fusion number Me over the bridges (0 when there are none).
double mean_fusion_number(std::span<const int> m);
double mean_fusion_number(std::span<const double> m_eff); // of a regularised rule (sum in bridge order)

// How the fusion number changes a bridge (selectable per scene; all compiled in, compared on one packing).
// Every variant is one row of fusion_rules() below, with its properties; nothing else special-cases a name.
enum class FusionVariant {
  none,       // pendular only: forces and volumes unchanged
  binary,     // F = 0 once m >= 1 (Jiang et al. 2004)
  reduce,     // F' = F / (1 + m), Wang & Li (2015) eq. (6); Yade's binaryFusion = False
  paper,      // eq. (6) plus eq. (5), the redistribution of the air volume (air_redistribution.hpp)
  smooth,     // eqs. (5), (6) with the regularised fusion number m_eff (fusion_regularised.hpp)
  hysteresis, // eqs. (5), (6) with pairs that fuse at margin +band, unfuse at -band (fusion_regularised.hpp)
};

// What the fusion number does to a bridge's force.
enum class FusedForce {
  pendular,   // F unchanged
  zero_fused, // F = 0 once m >= 1
  reduced,    // F / (1 + m), eq. (6)
};

// How a pair of caps on one particle counts towards the fusion numbers of its two bridges.
enum class OverlapMeasure {
  count,      // 1 if the caps meet (acos(u_a . u_c) <= da + dc), else 0: the paper's m, an integer
  ramp,       // a weight rising linearly from 0 to 1 across the band around first touch (m_eff, real)
  hysteresis, // 1 above margin +band, 0 below -band, in between the pair's previous state (an integer)
};

// One fusion rule: its name in scene files, force factor, overlap measure, whether it redistributes the air
// (eq. 5), whether it takes [fusion] band_deg, and where it comes from.
struct FusionRule {
  FusionVariant variant;
  const char* name;
  FusedForce force;
  OverlapMeasure measure;
  bool redistributes_air;
  const char* source;
  bool uses_band() const { return measure != OverlapMeasure::count; }
};

// The registry: one row per variant, in the order of the enum (parse, names, CLI and docs loop over it).
std::span<const FusionRule> fusion_rules();
const FusionRule& fusion_rule(FusionVariant v);
std::string fusion_variant_names(); // "none, binary, ...": the allowed values, for messages

FusionVariant parse_fusion_variant(const std::string& name); // InputError naming the allowed values
std::string to_string(FusionVariant v);

// The force of a bridge after fusion under variant v (m the paper's count).
double fused_force(FusionVariant v, double force, int m);
// The same for a fusion number that may be real (m_eff of the smooth rule); an integral m gives the same
// bits as the int overload.
inline double fused_force(FusedForce f, double force, double m) {
  switch (f) {
  case FusedForce::pendular:
    return force;
  case FusedForce::zero_fused:
    return m >= 1.0 ? 0.0 : force; // Jiang et al. (2004)
  case FusedForce::reduced:
    return force / (1.0 + m); // Wang & Li (2015) eq. (6)
  }
  return force;
}

} // namespace wetdem::capillary
