#include "dem/neighbours.hpp"

#include "core/errors.hpp"
#include "core/parallel_errors.hpp"
#include "dem/deterministic_sum.hpp"
#include "dem/thread_layout.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <tuple>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace wetdem::dem {

namespace {
auto key(const Pair& a) {
  return std::tuple(a.i, a.j, a.shift[0], a.shift[1], a.shift[2]);
}

bool lex_positive(const Shift& s) {
  if (s[0] != 0) return s[0] > 0;
  if (s[1] != 0) return s[1] > 0;
  return s[2] > 0;
}

// i < j, or i == j and a positive self-image: each image pair kept once.
bool canonical(std::uint32_t i, std::uint32_t j, const Shift& s) {
  return i < j || (i == j && lex_positive(s));
}

struct Grid {
  std::array<int, 3> n{};           // cells per direction
  std::array<int, 3> layers{};      // neighbour cell layers to visit per direction
  Vec3 size = Vec3::Zero();         // cell size per direction
  std::vector<std::uint32_t> start; // CSR: particles of cell c are order[start[c] .. start[c+1])
  std::vector<std::uint32_t> order;
  std::vector<Vec3> folded; // positions folded into the cell (periodic) / relative to the lowest (walls)
  std::vector<Shift> moved; // folded = position - moved .* L (periodic); zero with walls
  bool periodic = true;     // false: neighbour cells beyond the grid do not exist (no images)

  int flat(int a, int b, int c) const { return (a * n[1] + b) * n[2] + c; }
};

std::array<int, 3> cell_of(const Grid& g, const Vec3& x) {
  std::array<int, 3> c{};
  for (int k = 0; k < 3; ++k)
    c[k] = std::min(g.n[k] - 1, static_cast<int>(x[k] / g.size[k]));
  return c;
}

// The region the grid covers: the periodic cell, or (walls: no images) the bounding box of the positions, at
// least `reach` wide, so that particles outside the walls (overlapping them) are searched too.
void grid_region(const Particles& p, const PeriodicCell& cell, double reach, Vec3& lo, Vec3& extent) {
  if (cell.periodic()) {
    lo.setZero();
    extent = cell.lengths();
    return;
  }
  lo = p.position[0];
  Vec3 hi = lo;
  for (const Vec3& x : p.position) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  extent = (hi - lo).cwiseMax(Vec3::Constant(reach));
}

Grid build_grid(const Particles& p, const PeriodicCell& cell, double reach) {
  Grid g;
  g.periodic = cell.periodic();
  Vec3 lo, L;
  grid_region(p, cell, reach, lo, L);
  // At most ~2 cells per particle (a sparse cloud in a large cell must not allocate a huge grid).
  const double max_cells = 2.0 * static_cast<double>(p.size()) + 27.0;
  while ((L.array() / reach).floor().max(1.0).prod() > max_cells)
    reach *= 1.25;
  for (int k = 0; k < 3; ++k) {
    g.n[k] = std::max(1, static_cast<int>(std::floor(L[k] / reach)));
    g.size[k] = L[k] / g.n[k];
    g.layers[k] = std::max(1, static_cast<int>(std::ceil(reach / g.size[k])));
  }
  const std::size_t n = p.size();
  g.folded.resize(n);
  g.moved.resize(n);
  std::vector<int> home(n);
  g.start.assign(static_cast<std::size_t>(g.n[0]) * g.n[1] * g.n[2] + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    g.folded[i] = g.periodic ? cell.wrap(p.position[i], &g.moved[i]) : Vec3(p.position[i] - lo);
    if (!g.periodic) g.moved[i].setZero();
    const auto c = cell_of(g, g.folded[i]);
    home[i] = g.flat(c[0], c[1], c[2]);
    ++g.start[home[i] + 1];
  }
  for (std::size_t c = 1; c < g.start.size(); ++c)
    g.start[c] += g.start[c - 1];
  g.order.resize(n);
  std::vector<std::uint32_t> fill(g.start.begin(), g.start.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    g.order[fill[home[i]]++] = static_cast<std::uint32_t>(i);
  return g;
}

int floor_div(int a, int b) {
  return (a >= 0) ? a / b : -((-a + b - 1) / b);
}

// Candidates of particle i, sorted by (j, shift), appended to `out`.
void pairs_of(const Particles& p, const PeriodicCell& cell, const Grid& g, std::uint32_t i,
              double extra_range, std::vector<Pair>& local, std::vector<Pair>& out) {
  local.clear();
  const auto c = cell_of(g, g.folded[i]);
  for (int da = -g.layers[0]; da <= g.layers[0]; ++da)
    for (int db = -g.layers[1]; db <= g.layers[1]; ++db)
      for (int dc = -g.layers[2]; dc <= g.layers[2]; ++dc) {
        const std::array<int, 3> raw{c[0] + da, c[1] + db, c[2] + dc};
        Shift image = Shift::Zero();
        std::array<int, 3> t = raw;
        bool outside = false;
        for (int k = 0; k < 3; ++k) {
          if (!g.periodic) {
            outside = outside || raw[k] < 0 || raw[k] >= g.n[k];
            continue;
          }
          image[k] = floor_div(raw[k], g.n[k]);
          t[k] = raw[k] - image[k] * g.n[k];
        }
        if (outside) continue; // walls: no image beyond the grid
        const int tc = g.flat(t[0], t[1], t[2]);
        const Vec3 offset = cell.image_offset(image);
        for (std::uint32_t s = g.start[tc]; s < g.start[tc + 1]; ++s) {
          const std::uint32_t j = g.order[s];
          if (j < i || (j == i && !lex_positive(image))) continue;
          const double reach = p.radius[i] + p.radius[j] + extra_range;
          if ((g.folded[j] + offset - g.folded[i]).squaredNorm() > 1.01 * reach * reach) continue; // coarse
          // Back from folded to stored positions: shift = image - moved_j + moved_i; the exact test is
          // pair_gap's, on the stored positions, so that every caller sees the same gap.
          const Pair pr{i, j, Shift(image - g.moved[j] + g.moved[i])};
          if (pair_gap(p, cell, pr) <= extra_range) local.push_back(pr);
        }
      }
  std::sort(local.begin(), local.end());
  out.insert(out.end(), local.begin(), local.end());
}
} // namespace

void PairShift::throw_out_of_range(int component) {
  throw InputError("pair image shift component " + std::to_string(component) +
                   ": allowed is -127 .. 127 cells (positions that far outside the cell? fold them into it)");
}

bool operator<(const Pair& a, const Pair& b) {
  return key(a) < key(b);
}
bool operator==(const Pair& a, const Pair& b) {
  return key(a) == key(b);
}

double pair_gap(const Particles& p, const PeriodicCell& cell, const Pair& pr) {
  return cell.branch(p.position[pr.i], p.position[pr.j], pr.shift).norm() - p.radius[pr.i] - p.radius[pr.j];
}

std::vector<Pair> find_pairs(const Particles& p, const PeriodicCell& cell, double extra_range) {
  require_non_negative("neighbour extra range", extra_range);
  if (p.empty()) return {};
  const double reach = 2.0 * p.max_radius() + extra_range;
  const Grid g = build_grid(p, cell, reach);
  const auto n = static_cast<std::int64_t>(p.size());
  int threads = 1;
#ifdef _OPENMP
  if (go_parallel(p.size())) threads = omp_get_max_threads();
#endif
  // Contiguous blocks of i, one per thread asked for, concatenated in block order: the result is sorted by i
  // whatever the thread count. A team smaller than asked (inside another parallel region) takes the blocks in
  // turn.
  std::vector<std::vector<Pair>> blocks(static_cast<std::size_t>(threads));
  ParallelErrors errors;
#pragma omp parallel num_threads(threads)
  {
    const TeamSeat seat = team_seat();
    const int first = seat.first, stride = seat.stride;
    for (int t = first; t < threads; t += stride)
      errors.run(t, [&] {
        const std::int64_t lo = n * t / threads;
        const std::int64_t hi = n * (t + 1) / threads;
        std::vector<Pair> local;
        for (std::int64_t i = lo; i < hi; ++i)
          pairs_of(p, cell, g, static_cast<std::uint32_t>(i), extra_range, local, blocks[t]);
      });
  }
  errors.rethrow();
  std::vector<Pair> out;
  std::size_t total = 0;
  for (const auto& b : blocks)
    total += b.size();
  out.reserve(total);
  for (const auto& b : blocks)
    out.insert(out.end(), b.begin(), b.end());
  return out;
}

std::vector<Pair> find_pairs_brute_force(const Particles& p, const PeriodicCell& cell, double extra_range) {
  require_non_negative("neighbour extra range", extra_range);
  std::vector<Pair> out;
  const Vec3& L = cell.lengths();
  const double reach_max = 2.0 * p.max_radius() + extra_range;
  Shift span = Shift::Zero(); // walls: the spheres themselves only
  if (cell.periodic())
    for (int k = 0; k < 3; ++k)
      span[k] = static_cast<int>(std::ceil(reach_max / L[k])) + 1;
  for (std::uint32_t i = 0; i < p.size(); ++i)
    for (std::uint32_t j = i; j < p.size(); ++j)
      for (int a = -span[0]; a <= span[0]; ++a)
        for (int b = -span[1]; b <= span[1]; ++b)
          for (int c = -span[2]; c <= span[2]; ++c) {
            const Shift s(a, b, c);
            if (!canonical(i, j, s)) continue;
            const Pair pr{i, j, s};
            if (pair_gap(p, cell, pr) <= extra_range) out.push_back(pr);
          }
  std::sort(out.begin(), out.end());
  return out;
}

} // namespace wetdem::dem
