#pragma once
// The cap test shared by the fusion counts (fusion.cpp) and the regularised rules (fusion_regularised.cpp):
// internal to model/capillary.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>

namespace wetdem::capillary::detail {

// Caps of half-angles da, dc around unit axes with cosine `dot` meet iff acos(dot) <= da + dc (the exact
// test; Yade approximates acos). For da + dc < pi it is dot >= cos(da + dc) = cos da cos dc - sin da sin dc
// (cos decreases on [0, pi]), decided without a transcendental call per pair of bridges; within 1e-12 of the
// boundary, where the two forms may round differently (caps that exactly touch, as in a lattice at its
// critical angle), the acos form decides.
// The rare cases (caps at the boundary within 1e-12, or half-angles summing to pi or more) out of line.
[[gnu::noinline]] inline int caps_meet_exactly(double dot, double da, double dc) {
  if (da + dc >= std::numbers::pi) return 1;
  return std::acos(std::clamp(dot, -1.0, 1.0)) <= da + dc ? 1 : 0;
}
// 1 if the caps meet, else 0: the common case without a data-dependent branch (the outcome of a pair is
// random in a random packing; a mispredicted branch per pair costed more than the test).
inline int caps_meet(double dot, double da, double dc, double cos_da, double sin_da, double cos_dc,
                     double sin_dc) {
  const double margin = std::clamp(dot, -1.0, 1.0) - (cos_da * cos_dc - sin_da * sin_dc);
  if (!(std::abs(margin) > 1e-12) || da + dc >= std::numbers::pi) [[unlikely]]
    return caps_meet_exactly(dot, da, dc);
  return margin > 0.0 ? 1 : 0;
}

// The fusion count's single-precision cosines and sines (fusion.cpp, its lane groups) of test angles in
// [0, pi/2): the error bound its band's proof takes (tests/capillary/test_fusion_count.cpp measures it).
inline constexpr double lane_cos_sin_error = 5e-7;
void lane_cos_sin_of(const double* angle, float* cos_angle, float* sin_angle, std::size_t n);

// The pair kernel of the fusion count (fusion.cpp): the fastest the CPU runs (AVX-512 where present) or the
// portable one (GCC / Clang vector extensions), which tests select to check it where AVX-512 is present. Both
// give the same counts; not thread-safe to change during a count.
enum class PairKernel { fastest, portable };
PairKernel& fusion_pair_kernel();

} // namespace wetdem::capillary::detail
