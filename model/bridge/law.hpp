#pragma once
// The liquid bridge between two spheres under suction control: the interface every bridge law implements and
// the factory that builds a law by name (one row per law in bridge/registry.hpp). SI units throughout (m, Pa,
// N/m, rad, m^3, N).
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace wetdem::bridge {

// Two spheres of radii r1, r2 with surface gap `gap` >= 0, matric suction ua - uw = `suction` >= 0, contact
// angle `contact_angle` in [0, pi/2) and liquid surface tension `surface_tension` > 0.
struct BridgeQuery {
  double r1, r2, gap, suction, contact_angle = 0.0, surface_tension = 0.0728;
};

struct BridgeState {
  bool exists = false;                             // false past rupture (volume = force = 0)
  double volume = 0, force = 0;                    // m^3, N (attractive force, positive)
  double filling_angle_1 = 0, filling_angle_2 = 0; // rad, half-angle of the wetted cap seen from centre 1 / 2
  double neck_radius = 0, rupture_gap = 0;         // m
};

// The figures of a BridgeState besides `exists`, by name, in the order wetdem reports them (`wetdem bridge`,
// the Python module's BridgeLaw.evaluate).
struct BridgeStateField {
  const char* name;
  double BridgeState::*member;
};
inline constexpr std::array<BridgeStateField, 6> bridge_state_fields{
    {{"volume", &BridgeState::volume},
     {"force", &BridgeState::force},
     {"filling_angle_1", &BridgeState::filling_angle_1},
     {"filling_angle_2", &BridgeState::filling_angle_2},
     {"neck_radius", &BridgeState::neck_radius},
     {"rupture_gap", &BridgeState::rupture_gap}}};

// What a law may keep for one pair between calls of evaluate_pairs(): the caller holds one per pair (e.g. per
// candidate of a Verlet list) and hands it back with that pair's next query. Only the law instance that wrote
// it (`owner`) reads it, and it changes only the cost, never a result. What the values mean is the law's own
// (the table law's layout: bridge/table_kernels.hpp); each law declares how many it uses,
// pair_memo_values(), at most `capacity`. 128 B, two cache lines: one is kept per DEM pair.
struct alignas(64) PairMemo {
  static constexpr int capacity = 15; // the most any law declares (the table law)
  double values[capacity] = {};
  std::uint32_t owner = 0; // 0: empty (the table law: an id of the law and the run's Su / gamma)
  std::int32_t tag = -1;   // a small integer the law may keep (the table law: its stencil's node)
};
static_assert(sizeof(PairMemo) == 128);

// A run of pairs sharing suction, contact angle and surface tension, as arrays of n (the bridge network's
// layout: no query structure per pair, the run's checks once), and the answers, arrays of n: whether a bridge
// exists and its volume, force, filling angles (0 past rupture) and rupture gap; no neck radius. `volume`
// may be nullptr where no volume is asked for (it is then not written; the memo path of a law keeping memos
// never answers one, evaluate_run below).
struct PairRun {
  std::size_t n = 0;
  const double* r1 = nullptr;
  const double* r2 = nullptr;
  const double* gap = nullptr;
  double suction = 0.0, contact_angle = 0.0, surface_tension = 0.0728;
  PairMemo* const* memo = nullptr; // one per pair, as evaluate_pairs(); nullptr: none, as evaluate_many()
  // The pair's query (e.g. to find a failing one with evaluate()).
  BridgeQuery query(std::size_t k) const {
    return {r1[k], r2[k], gap[k], suction, contact_angle, surface_tension};
  }
};
struct PairAnswers {
  bool* exists = nullptr;
  double* volume = nullptr;
  double* force = nullptr;
  double* filling_angle_1 = nullptr;
  double* filling_angle_2 = nullptr;
  double* rupture_gap = nullptr;
  // Answer k from a BridgeState (its neck radius dropped).
  void set(std::size_t k, const BridgeState& b) const {
    exists[k] = b.exists;
    if (volume) volume[k] = b.volume;
    force[k] = b.force;
    filling_angle_1[k] = b.filling_angle_1;
    filling_angle_2[k] = b.filling_angle_2;
    rupture_gap[k] = b.rupture_gap;
  }
};

class BridgeLaw {
public:
  virtual ~BridgeLaw() = default;
  virtual std::string_view name() const = 0;
  // Const and thread-safe (called inside OpenMP loops). Throws InputError outside the law's validity range;
  // past rupture returns exists = false with zero volume and force.
  virtual BridgeState evaluate(const BridgeQuery& q) const = 0;
  // Many bridges at once (out.size() == queries.size()), serial, in order; same results as evaluate() on
  // each. The default loops over evaluate(); a law may override it to share work between queries (e.g. the
  // table's suction slice). Called by the capillary network inside its own OpenMP loop, one chunk per thread.
  virtual void evaluate_many(std::span<const BridgeQuery> queries, std::span<BridgeState> out) const;
  // As evaluate_many, with memos[i] kept by the caller for the pair of queries[i] (not shared between threads
  // or between pairs evaluated in one call): the DEM step's path. Bitwise the results of evaluate_many,
  // except the volume and neck_radius, which a law keeping memos leaves 0 (a DEM step needs the force and
  // the filling angles; the table law's memo holds those three fields); the default ignores the memos.
  virtual void evaluate_pairs(std::span<const BridgeQuery> queries, std::span<BridgeState> out,
                              std::span<PairMemo* const> memos) const;
  // The run's pairs: bitwise the answers of evaluate_pairs() (run.memo given) or evaluate_many() (no memos)
  // on its queries, whatever the run's length; throws their InputError. With run.memo a law keeping memos
  // neither reads nor writes out.volume (it may be nullptr). The default calls them in chunks; a law may
  // override it to work on the arrays directly (the table law's memo lookups).
  virtual void evaluate_run(const PairRun& run, const PairAnswers& out) const;
  // How many of PairMemo::values evaluate_pairs() uses (0: it keeps nothing per pair).
  virtual int pair_memo_values() const { return 0; }
  // The largest gap (m) at which a stable bridge exists at this suction.
  virtual double rupture_gap(double r1, double r2, double suction, double contact_angle,
                             double surface_tension) const = 0;
};

struct BridgeLawOptions {
  std::string table_file;              // `table`: HDF5 file written by `wetdem bridge-table`
  std::string volume_law = "toroidal"; // willett, rabinovich, mikami: the law giving V under suction control
};

// The law names make_bridge_law() accepts, in the registry's order (bridge/registry.hpp).
const std::vector<std::string>& bridge_law_names();

// names: young-laplace, table, toroidal, willett, rabinovich, mikami; an unknown name -> InputError listing
// them.
std::unique_ptr<BridgeLaw> make_bridge_law(std::string_view name, const BridgeLawOptions& options = {});

} // namespace wetdem::bridge
