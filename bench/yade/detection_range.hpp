#pragma once
// Yade's detection range for a side-by-side run (bench/yade/run.sh): Yade finds an interaction where the
// surface gap is at most (f - 1)(R1 + R2) (Ig2_Sphere_Sphere_ScGeom interactionDetectionFactor f, the same f
// as Bo1_Sphere_Aabb aabbEnlargeFactor), and on the drying path every interaction it finds tries a meniscus.
// The narrowest f that still finds wetdem's bridge set is the one that costs Yade least: these ratios
// gap / (R1 + R2) give it (f = 1 + ratio, run.sh adds a relative margin of 1e-6).
#include "bridge/law.hpp"
#include "capillary/bridge_network.hpp"

#include <span>

namespace wetdem::bench {

// max over the bridges of gap / (r_i + r_j) (0 for contacts only, overlaps count as 0): on a fixed skeleton
// the narrowest range that finds exactly the pairs wetdem gives a bridge.
double bridge_gap_ratio(std::span<const double> radius, const capillary::BridgeNetwork& net);

// max over radius pairs r_min <= r1 <= r2 <= r_max (a 33 x 33 geometric grid, both ends included) of
// rupture_gap(r1, r2) / (r1 + r2) at this suction: the range that finds every pair able to hold a bridge
// however the particles move (a relaxed skeleton).
double rupture_gap_ratio(const bridge::BridgeLaw& law, double r_min, double r_max, double suction,
                         const capillary::CapillarySettings& s);

} // namespace wetdem::bench
