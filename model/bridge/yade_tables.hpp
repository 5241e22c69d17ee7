#pragma once
// Tables of a wetdem bridge law in the text format that Yade 2023.02a's capillary law
// (Law2_ScGeom_CapillaryPhys_Capillarity, files M(r=1) ... M(r=10)) reads, so that both codes run the same
// bridge physics side by side (bench/yade, issue #15). The format, as that law reads it
// (bench/yade/README.md, "Yade's table format"):
//   line 1: the radius ratio r = R2 / R1 (the file's name), line 2: the number of D* blocks, then per block
//   (strictly increasing D*, the first at D* = 0) a header line "n 0 0 0 0 0 0 0" with its n >= 2 rows, and
//   rows of 8 numbers "D* P* V* F* delta1 delta2 nn11 nn33" in strictly increasing P*.
// Yade's groups are scaled by the LARGER radius R2 and the surface tension gamma:
//   D* = D / R2, P* = Su R2 / gamma, V* = V / R2^3, F* = F / (2 pi gamma R2),
// delta1 = filling angle on the smaller sphere R1, delta2 on R2, both in degrees; nn11 and nn33 (liquid-gas
// surface integrals, used by Yade only for its interface-area output) are written as 0. Yade reads a suction
// beyond a block's last row as rupture, so each block ends with the exact rupture suction of its gap.
#include "bridge/law.hpp"

#include <string>
#include <vector>

namespace wetdem::bridge {

struct YadeTableGrid {
  int distances = 80; // D* blocks per file in [0, D*_rupt(first P*)] (Yade's historical 80)
  // D*_k = D*_max (k / (n - 1))^2 instead of linear: dense at small gaps, where the bridges of high suction
  // live (their rupture gap shrinks with suction) and where Yade's linear blend with the next block's zero
  // past rupture otherwise keeps ruptured bridges alive.
  bool quadratic_distances = false;
  int pressures = 350;        // P* values per block: 0, then geometric from p_min to p_max (historical 350)
  double p_min = 0.002;       // first positive P* (historical)
  double p_max = 1.0e4;       // last P*
  double contact_angle = 0.0; // rad; Yade's own files assume 0
};

// The ten radius ratios, in the order and spelling of Yade's file names M(r=1) ... M(r=10): Yade reads
// exactly these files, in this order.
const std::vector<std::string>& yade_ratio_names();

struct YadeTableReport {
  long rows = 0;         // bridge configurations written
  long out_of_range = 0; // grid points where the law threw InputError (left out; Yade interpolates over them)
  std::vector<std::string> paths; // the files written, in yade_ratio_names() order
};

// Writes dir/M(r=1) ... dir/M(r=10), each through the checked atomic writer (io/atomic_file.hpp). Each D*
// block lists the P* grid values at which a bridge exists, then the exact rupture suction of that gap (found
// by bisection on the law's rupture gap), so that Yade's linear interpolation reaches rupture. Throws
// InputError for a bad grid (naming the option) or if dir cannot be written.
YadeTableReport write_yade_tables(const BridgeLaw& law, const std::string& dir, const YadeTableGrid& grid);

} // namespace wetdem::bridge
